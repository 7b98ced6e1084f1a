// packoracle/scene3d.hpp — 3D packing scenes: container, stones, exact poses (§2, issue #4).
// Number model: exact rationals. Every number is read from its JSON TEXT by read_number (then the
// --numbers model). A rational quaternion q gives the EXACT rotation R = M(q)/|q|² (no square root);
// a 3×3 matrix is applied exactly as given and, if not exactly orthonormal with det +1, the pose is
// flagged not_rigid with its exact deviation (never repaired). Posed vertices R·v + t are exact.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "packoracle/mesh.hpp"

namespace packoracle {

using Matrix3 = std::array<std::array<Rational, 3>, 3>;

struct Pose {
  enum class Kind { identity, quaternion, matrix } kind = Kind::identity;
  std::array<Rational, 4> quaternion;  // [w, x, y, z] as given (kind == quaternion)
  Matrix3 rotation;                    // the exact linear part applied to vertices
  Point3 translation;
  bool rigid = true;                   // RᵀR = I and det R = 1, exactly
  Rational orthonormality_deviation;   // max_ij |(RᵀR − I)_ij|
  Rational det_minus_one;              // det R − 1
};

// The pose reader read_pose (scenes and heightmap-check --pose) is in packoracle/scene3d_json.hpp.
// Fills rigid / orthonormality_deviation / det_minus_one from pose.rotation.
void assess_rigidity(Pose& pose);
Point3 apply(const Pose& pose, const Point3& v);
Mesh posed(const Mesh& m, const Pose& pose);

struct SceneStone {
  std::string id;        // the JSON id (a string, or an integer printed as its decimal text)
  bool id_is_number = false;
  std::string mesh_path;  // as resolved (relative to the scene file's folder)
  std::string mesh_text;  // as written in the scene (echoed in the output)
  std::size_t mesh_index = 0;  // into Scene::meshes (each distinct file loaded once)
  Pose pose;
  Mesh placed;  // posed mesh, exact
};

struct Scene {
  enum class ContainerKind { box, mesh } container_kind = ContainerKind::box;
  Box3 box;                    // container box (kind == box); for a mesh container, its bbox
  std::string container_path;  // kind == mesh (resolved)
  std::string container_text;  // as written in the scene
  Mesh container_mesh;         // kind == mesh
  std::vector<std::string> mesh_paths;  // distinct stone mesh files, in first-use order
  std::vector<Mesh> meshes;             // loaded once each
  std::vector<SceneStone> stones;
  NumberModel numbers = NumberModel::decimal;
};

// Reads a scene document (see docs/certify3d.md). Mesh paths are relative to the folder of
// `scene_path`. Throws Error (unknown_key, missing_key, wrong_type, bad_number, io_error,
// mesh_syntax, invalid_argument) with item = stone index where one is concerned.
// A reader (src/io/3d/scene3d_json.cpp); read_scene_json, from a parsed document, is in
// packoracle/scene3d_json.hpp.
Scene read_scene(const std::string& scene_path, NumberModel model = NumberModel::decimal);

}  // namespace packoracle
