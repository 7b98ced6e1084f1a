// SettleReport / contacts / settled scene -> JSON (issue #10; docs/stability.md §settle output).
#include <filesystem>

#include "packoracle/settle_json.hpp"

namespace packoracle {

namespace {

OrderedJson p3(const Point3& p) { return OrderedJson::array({to_json(p.x), to_json(p.y), to_json(p.z)}); }
OrderedJson p3d(const Point3& p) { return OrderedJson::array({to_double(p.x), to_double(p.y), to_double(p.z)}); }
OrderedJson id_json(const SceneStone& s) {
  if (s.id_is_number) return OrderedJson::parse(s.id);
  return OrderedJson(s.id);
}

// One contact seen from stone `self` (the normal points into `self`).
OrderedJson contact_json(const Contact& c, std::size_t self, const Scene& scene) {
  OrderedJson o = OrderedJson::object();
  const bool flip = c.other == ContactOther::stone && c.b == self;
  if (c.other == ContactOther::stone) o["with"] = id_json(scene.stones[flip ? c.a : c.b]);
  else o["with"] = to_string(c.other);
  if (c.other == ContactOther::wall) o["wall"] = c.wall;
  o["kind"] = to_string(c.kind);
  OrderedJson pts = OrderedJson::array();
  for (const Point3& p : c.points) pts.push_back(p3(p));
  o["points"] = std::move(pts);
  if (c.normal_known) {
    const Point3 n = flip ? Point3{-c.normal.x, -c.normal.y, -c.normal.z} : c.normal;
    o["normal"] = p3(n);
    o["normal_double"] = p3d(n);
  } else {
    o["normal"] = nullptr;
  }
  return o;
}

}  // namespace

OrderedJson contacts_json(const std::vector<Contact>& contacts, const Scene& scene) {
  OrderedJson a = OrderedJson::array();
  for (const Contact& c : contacts) {
    OrderedJson o = contact_json(c, c.a, scene);
    OrderedJson full = OrderedJson::object();
    full["stone"] = id_json(scene.stones[c.a]);
    for (auto it = o.begin(); it != o.end(); ++it) full[it.key()] = it.value();
    a.push_back(std::move(full));
  }
  return a;
}

OrderedJson to_json(const SettleReport& r, const Scene& scene) {
  OrderedJson doc = OrderedJson::object();
  doc["fixpoint"] = r.fixpoint;
  doc["rounds"] = r.rounds;
  OrderedJson stones = OrderedJson::array();
  for (std::size_t i = 0; i < r.stones.size(); ++i) {
    const SettleStone& s = r.stones[i];
    OrderedJson o = OrderedJson::object();
    o["id"] = id_json(scene.stones[i]);
    put_exact(o, "drop", s.drop);
    o["translation"] = p3(s.translation);
    OrderedJson cs = OrderedJson::array();
    for (const Contact& c : r.contacts)
      if (c.a == i || (c.other == ContactOther::stone && c.b == i)) cs.push_back(contact_json(c, i, scene));
    o["contacts"] = std::move(cs);
    o["final_drop"] = s.final_drop ? to_json(*s.final_drop) : OrderedJson(nullptr);
    o["overlapping"] = s.overlapping ? id_json(scene.stones[*s.overlapping]) : OrderedJson(nullptr);
    stones.push_back(std::move(o));
  }
  doc["stones"] = std::move(stones);
  doc["moved_per_round"] = r.moved_per_round;
  OrderedJson ov = OrderedJson::array();
  for (const auto& [a, b] : r.overlaps_at_start) ov.push_back(OrderedJson::array({id_json(scene.stones[a]), id_json(scene.stones[b])}));
  doc["overlaps_at_start"] = std::move(ov);
  doc["contact_count"] = r.contacts.size();
  doc["motion"] = "translation only";
  return doc;
}

OrderedJson scene_document(const Scene& scene, const std::optional<std::string>& out_dir) {
  namespace fs = std::filesystem;
  auto path_of = [&](const std::string& text, const std::string& resolved) {
    if (!out_dir) return text;
    const fs::path base = fs::absolute(out_dir->empty() ? fs::path(".") : fs::path(*out_dir));
    return fs::absolute(resolved).lexically_normal().lexically_relative(base.lexically_normal()).string();
  };
  OrderedJson doc = OrderedJson::object();
  OrderedJson c = OrderedJson::object();
  if (scene.container_kind == Scene::ContainerKind::box) {
    OrderedJson b = OrderedJson::object();
    b["min"] = p3(scene.box.min);
    b["max"] = p3(scene.box.max);
    c["box"] = std::move(b);
  } else {
    c["mesh"] = path_of(scene.container_text, scene.container_path);
  }
  doc["container"] = std::move(c);
  OrderedJson stones = OrderedJson::array();
  for (const SceneStone& s : scene.stones) {
    OrderedJson o = OrderedJson::object();
    o["id"] = id_json(s);
    o["mesh"] = path_of(s.mesh_text, s.mesh_path);
    OrderedJson pose = OrderedJson::object();
    if (s.pose.kind == Pose::Kind::quaternion) {
      OrderedJson q = OrderedJson::array();
      for (const Rational& x : s.pose.quaternion) q.push_back(to_json(x));
      pose["quaternion"] = std::move(q);
    } else if (s.pose.kind == Pose::Kind::matrix) {
      OrderedJson m = OrderedJson::array();
      for (const auto& row : s.pose.rotation) m.push_back(OrderedJson::array({to_json(row[0]), to_json(row[1]), to_json(row[2])}));
      pose["matrix"] = std::move(m);
    }
    pose["translation"] = p3(s.pose.translation);
    o["pose"] = std::move(pose);
    stones.push_back(std::move(o));
  }
  doc["stones"] = std::move(stones);
  return doc;
}

}  // namespace packoracle
