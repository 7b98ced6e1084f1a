// packoracle/mesh_json.hpp — JSON of the 3D primitives (Point3, Box3) and the `--format text` form
// of the 3D command documents (issue #9: writers live in src/io, the kernels build typed values).
// Number model: exact rationals written as "p/q" strings; doubles (display only) where a key
// ends in _double.
#pragma once
#include <string>

#include "packoracle/json_io.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {

OrderedJson to_json(const Point3& p);  // ["x", "y", "z"] as "p/q"
OrderedJson to_json(const Box3& b);    // {"min": [...], "max": [...]}
OrderedJson to_json_double(const Point3& p);  // [x, y, z] as the nearest doubles (display only)

// `--format text` of mesh-check / proxy-check / heightmap-check: one "key: value" line per
// top-level member (strings bare, other values as compact JSON).
std::string key_value_text(const OrderedJson& doc);

}  // namespace packoracle
