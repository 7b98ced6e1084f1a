// packoracle/scene3d_json.hpp — the scene and pose readers (JSON in) and the pose writer
// (issue #9: reading documents is an io concern; the kernels take the typed Scene / Pose).
// Number model: every number is read from its JSON TEXT by read_number, then the --numbers model;
// the pose writer prints exact "p/q" strings.
#pragma once
#include <string>

#include "packoracle/json_io.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle {

// The one pose reader (scenes and heightmap-check --pose): {"quaternion": [w,x,y,z] | "matrix":
// [[..],[..],[..]], "translation": [x,y,z]}, every number exact. A quaternion gives R =
// quaternion_to_matrix(q) (mesh.hpp); a matrix is applied as given and assessed (assess_rigidity).
// Throws invalid_argument for q = 0 and for det R ≤ 0: a reflection (or a collapse) is not a rigid
// motion (issue #14); wrong_type / bad_number / unknown_key for malformed input.
Pose read_pose(const Json& v, NumberModel model, const std::string& where);
// read_scene (scene3d.hpp) from an already parsed document; `base_dir` resolves relative mesh paths.
Scene read_scene_json(const Json& doc, const std::string& base_dir, NumberModel model = NumberModel::decimal);

// {"matrix": [[...] x3], "translation": [x, y, z], "rigid": "rigid" | "not_rigid"} (heightmap-check).
OrderedJson pose_json(const Pose& pose);

}  // namespace packoracle
