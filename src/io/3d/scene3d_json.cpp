// Scene and pose documents -> typed Scene / Pose (issue #4 §scene, moved to io by issue #9), and
// the pose writer of heightmap-check.
#include "packoracle/scene3d_json.hpp"

#include <filesystem>
#include <map>

#include "packoracle/error.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/mesh_json.hpp"

namespace packoracle {

namespace {

Point3 read_point3(const Json& v, NumberModel model, const std::string& where) {
  if (!v.is_array() || v.size() != 3) throw Error(ErrorCode::wrong_type, where + " must be [x, y, z]");
  return {read_number(v[0], model, where + "[0]"), read_number(v[1], model, where + "[1]"),
          read_number(v[2], model, where + "[2]")};
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

const std::string& read_string(const Json& v, const std::string& where) {
  if (!v.is_string()) throw Error(ErrorCode::wrong_type, where + " must be a string");
  return v.get_ref<const std::string&>();
}

}  // namespace

Pose read_pose(const Json& v, NumberModel model, const std::string& where) {
  check_keys(v, {"quaternion", "matrix", "translation"}, where);
  Pose pose;
  for (auto& row : pose.rotation)
    for (auto& e : row) e = 0;
  for (int i = 0; i < 3; ++i) pose.rotation[i][i] = 1;
  pose.translation = {0, 0, 0};
  const bool has_q = v.contains("quaternion"), has_m = v.contains("matrix");
  if (has_q && has_m) throw Error(ErrorCode::invalid_argument, where + ": give either quaternion or matrix, not both");
  if (has_q) {
    const Json& q = v["quaternion"];
    if (!q.is_array() || q.size() != 4) throw Error(ErrorCode::wrong_type, where + ".quaternion must be [w, x, y, z]");
    for (int i = 0; i < 4; ++i)
      pose.quaternion[i] = read_number(q[i], model, where + ".quaternion[" + std::to_string(i) + "]");
    pose.kind = Pose::Kind::quaternion;
    try {
      pose.rotation = quaternion_to_matrix(pose.quaternion[0], pose.quaternion[1], pose.quaternion[2], pose.quaternion[3]);
    } catch (const Error& e) {
      throw Error(e.code(), where + ": " + e.message());
    }
  } else if (has_m) {
    const Json& m = v["matrix"];
    if (!m.is_array() || m.size() != 3) throw Error(ErrorCode::wrong_type, where + ".matrix must be 3 rows of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      if (!m[i].is_array() || m[i].size() != 3)
        throw Error(ErrorCode::wrong_type, where + ".matrix must be 3 rows of 3 numbers");
      for (int j = 0; j < 3; ++j)
        pose.rotation[i][j] =
            read_number(m[i][j], model, where + ".matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]");
    }
    pose.kind = Pose::Kind::matrix;
    if (sgn(determinant(pose.rotation)) <= 0)
      throw Error(ErrorCode::invalid_argument,
                  where + ".matrix has det " + to_string(determinant(pose.rotation)) +
                      " <= 0: a reflection or collapse is not a rigid motion");
  }
  if (v.contains("translation")) pose.translation = read_point3(v["translation"], model, where + ".translation");
  assess_rigidity(pose);
  return pose;
}

Scene read_scene_json(const Json& doc, const std::string& base_dir, NumberModel model) {
  Scene s;
  s.numbers = model;
  check_keys(doc, {"container", "stones"}, "scene");
  const Json& c = require(doc, "container", "scene");
  check_keys(c, {"box", "mesh"}, "scene.container");
  if (c.contains("box") == c.contains("mesh"))
    throw Error(ErrorCode::invalid_argument, "scene.container: give exactly one of box, mesh");
  if (c.contains("box")) {
    const Json& b = c["box"];
    check_keys(b, {"min", "max"}, "scene.container.box");
    s.box.min = read_point3(require(b, "min", "scene.container.box"), model, "scene.container.box.min");
    s.box.max = read_point3(require(b, "max", "scene.container.box"), model, "scene.container.box.max");
    if (!(s.box.min.x < s.box.max.x && s.box.min.y < s.box.max.y && s.box.min.z < s.box.max.z))
      throw Error(ErrorCode::invalid_argument, "scene.container.box: min must be < max in x, y and z");
    s.container_kind = Scene::ContainerKind::box;
  } else {
    s.container_kind = Scene::ContainerKind::mesh;
    s.container_text = read_string(c["mesh"], "scene.container.mesh");
    s.container_path = resolve(base_dir, s.container_text);
    s.container_mesh = read_mesh(s.container_path, model);
    const MeshReport rep = check_mesh(s.container_mesh);
    if (!rep.valid) {
      const Error& e = *rep.error;
      throw Error(e.code(), "container mesh '" + s.container_path + "': " + e.message(), std::nullopt, e.vertex());
    }
    s.box = bounding_box(s.container_mesh);
  }
  const Json& stones = require(doc, "stones", "scene");
  if (!stones.is_array()) throw Error(ErrorCode::wrong_type, "scene.stones must be an array");
  std::map<std::string, std::size_t> mesh_index;
  std::map<std::string, long> seen_ids;
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const long item = static_cast<long>(i);
    const std::string where = "scene.stones[" + std::to_string(i) + "]";
    try {
      const Json& st = stones[i];
      check_keys(st, {"id", "mesh", "pose"}, where);
      SceneStone stone;
      const Json& id = require(st, "id", where);
      if (id.is_string()) {
        stone.id = id.get<std::string>();
      } else if (id.is_number_integer()) {
        stone.id = id.is_number_unsigned() ? std::to_string(id.get<std::uint64_t>()) : std::to_string(id.get<std::int64_t>());
        stone.id_is_number = true;
      } else {
        throw Error(ErrorCode::wrong_type, where + ".id must be a string or an integer");
      }
      if (!seen_ids.emplace(stone.id, item).second)
        throw Error(ErrorCode::invalid_argument, where + ": duplicate id '" + stone.id + "'");
      stone.mesh_text = read_string(require(st, "mesh", where), where + ".mesh");
      stone.mesh_path = resolve(base_dir, stone.mesh_text);
      auto it = mesh_index.find(stone.mesh_path);
      if (it == mesh_index.end()) {
        it = mesh_index.emplace(stone.mesh_path, s.meshes.size()).first;
        s.mesh_paths.push_back(stone.mesh_path);
        s.meshes.push_back(read_mesh(stone.mesh_path, model));  // each distinct file once
      }
      stone.mesh_index = it->second;
      if (st.contains("pose")) stone.pose = read_pose(st["pose"], model, where + ".pose");
      else {
        for (auto& row : stone.pose.rotation)
          for (auto& e : row) e = 0;
        for (int k = 0; k < 3; ++k) stone.pose.rotation[k][k] = 1;
        stone.pose.translation = {0, 0, 0};
      }
      stone.placed = posed(s.meshes[stone.mesh_index], stone.pose);
      s.stones.push_back(std::move(stone));
    } catch (const Error& e) {
      throw e.with_item(item);
    }
  }
  return s;
}

Scene read_scene(const std::string& scene_path, NumberModel model) {
  const Json doc = read_json_file(scene_path);
  std::string base;
  if (scene_path != "-") base = std::filesystem::path(scene_path).parent_path().string();
  return read_scene_json(doc, base, model);
}

OrderedJson pose_json(const Pose& pose) {
  OrderedJson rows = OrderedJson::array();
  for (const auto& row : pose.rotation) rows.push_back(OrderedJson::array({to_json(row[0]), to_json(row[1]), to_json(row[2])}));
  OrderedJson doc = OrderedJson::object();
  doc["matrix"] = rows;
  doc["translation"] = to_json(pose.translation);
  doc["rigid"] = pose.rigid ? "rigid" : "not_rigid";
  return doc;
}

}  // namespace packoracle
