// packoracle/mesh.hpp — triangle meshes of stones and containers (§2, issue #4).
// Number model: exact rationals. Text coordinates are read from the file's TEXT with parse_exact,
// binary ones (binary PLY / STL) as the exact value of the stored binary32/binary64 number; both
// are then reinterpreted by the NumberModel. Never rounded through a double.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "packoracle/rational.hpp"

namespace packoracle {

struct Point3 {
  Rational x, y, z;
  friend bool operator==(const Point3& a, const Point3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const Point3& a, const Point3& b) { return !(a == b); }
};

struct Box3 {
  Point3 min, max;
};

struct Mesh {
  std::vector<Point3> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // triangles, indices into vertices (0-based)
};

// Reads OBJ, PLY (ASCII, binary little/big endian), OFF or STL (ASCII, or binary when the size is
// 84 + 50·n) by file extension; polygons with more than 3 vertices are fan-triangulated only if
// planar and strictly convex (exact check), else mesh_syntax. Throws Error(mesh_syntax, io_error,
// bad_number, number_too_large) naming the line (binary bodies: the byte offset).
Mesh read_mesh(const std::string& path, NumberModel model = NumberModel::decimal);
void write_off(const Mesh& m, const std::string& path);
void write_obj(const Mesh& m, const std::string& path);

// --- additions (part A) ----------------------------------------------------------------------
// Same as read_mesh on the file's bytes already in memory; `format` is "obj", "ply", "off" or "stl";
// `source_name` is used in error messages ("NAME:LINE: ...").
Mesh read_mesh_text(const std::string& text, const std::string& format, const std::string& source_name,
                    NumberModel model = NumberModel::decimal);
// "obj" | "ply" | "off" | "stl" from the file extension (case-insensitive); throws mesh_syntax.
std::string mesh_format_of(const std::string& path);
// OFF / OBJ text. Coordinates with a terminating decimal expansion are written as exact decimals;
// any other rational is written "p/q" (read back exactly by read_mesh; other tools may refuse it).
std::string off_text(const Mesh& m);
std::string obj_text(const Mesh& m);

// Exact rigid-motion helpers (scene poses, heightmap-check --pose): p ↦ R·p + t.
using Matrix3 = std::array<std::array<Rational, 3>, 3>;
// R = M(q)/|q|² for q = (w,x,y,z) ≠ 0: an exact rotation for every nonzero rational q.
// Throws invalid_argument for q = 0.
Matrix3 quaternion_to_matrix(const Rational& w, const Rational& x, const Rational& y, const Rational& z);
Point3 apply(const Matrix3& r, const Point3& t, const Point3& p);
// Applies p ↦ R·p + t to every vertex; if det R < 0 the faces are flipped so that an outward
// mesh stays outward.
Mesh transformed(const Mesh& m, const Matrix3& r, const Point3& t);
Rational determinant(const Matrix3& r);

}  // namespace packoracle
