// packoracle/mesh_check_json.hpp — writers of the typed MeshReport (issue #9; keys in
// docs/geom3d.md). The kernel (src/geom3d/mesh_check.cpp) builds the report; these only format it.
// Number model: exact rationals as "p/q" strings, each with its `_double` companion.
#pragma once
#include <string>

#include "packoracle/mesh_check.hpp"
#include "packoracle/mesh_json.hpp"

namespace packoracle {

// {"valid", "closed", "manifold", "oriented", "self_intersections", "components", "genus", "volume",
//  "center_of_mass", "bbox", ...} (docs/geom3d.md); `error` member added when !valid.
OrderedJson to_json(const MeshReport& r);
// The document of `packoracle mesh-check FILE`: {"file", "numbers", "require_simple"} + to_json(r).
OrderedJson mesh_check_document(const MeshReport& r, const std::string& file, NumberModel numbers, bool require_simple);

}  // namespace packoracle
