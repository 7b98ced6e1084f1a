// Diff3dReport -> JSON (issue #10; docs/stability.md §diff3d output).
#include "packoracle/diff3d_json.hpp"

namespace packoracle {

namespace {

OrderedJson id_json(const SceneStone& s) {
  if (s.id_is_number) return OrderedJson::parse(s.id);
  return OrderedJson(s.id);
}
OrderedJson p3(const Point3& p) { return OrderedJson::array({to_json(p.x), to_json(p.y), to_json(p.z)}); }
OrderedJson p3d(const Point3& p) { return OrderedJson::array({to_double(p.x), to_double(p.y), to_double(p.z)}); }
void exact(OrderedJson& o, const char* key, const Rational& x) {
  o[key] = to_json(x);
  o[std::string(key) + "_double"] = to_double(x);
}

OrderedJson stone_json(const Diff3dStone& d, std::size_t i, const Scene& peer, const Scene* ref) {
  OrderedJson o = OrderedJson::object();
  o["id"] = id_json(peer.stones[i]);
  o["valid"] = d.valid;
  o["inside"] = d.inside;
  o["rigid"] = d.rigid;
  exact(o, "interpenetration", d.interpenetration);
  OrderedJson ov = OrderedJson::array();
  for (const Diff3dOverlap& x : d.overlaps) {
    OrderedJson e = OrderedJson::object();
    e["with"] = id_json(peer.stones[x.with]);
    exact(e, "volume", x.volume);
    ov.push_back(std::move(e));
  }
  o["overlaps"] = std::move(ov);
  if (d.drop) exact(o, "drop", *d.drop);
  else o["drop"] = nullptr;
  o["drop_event"] = to_string(d.drop_event);
  if (d.drop_against) o["drop_against"] = id_json(peer.stones[*d.drop_against]);
  if (ref) {
    if (!d.pose) {
      o["pose_diff"] = nullptr;
    } else {
      OrderedJson p = OrderedJson::object();
      p["translation_delta"] = p3(d.pose->translation_delta);
      p["translation_delta_double"] = p3d(d.pose->translation_delta);
      exact(p, "rotation_delta_max", d.pose->rotation_delta_max);
      exact(p, "displacement_max", d.pose->displacement_max);
      p["same_mesh"] = d.pose->same_mesh;
      o["pose_diff"] = std::move(p);
    }
  }
  return o;
}

}  // namespace

OrderedJson to_json(const Diff3dReport& r, const Scene& peer, const Scene* ref) {
  OrderedJson doc = OrderedJson::object();
  doc["at_rest"] = r.at_rest;
  OrderedJson s = OrderedJson::object();
  s["stones"] = r.stones.size();
  s["overlapping_pairs"] = r.overlapping_pairs;
  s["stones_with_drop"] = r.stones_with_drop;
  s["stones_falling"] = r.stones_falling;
  s["outside"] = r.outside;
  s["invalid"] = r.invalid;
  exact(s, "interpenetration_total", r.interpenetration_total);
  exact(s, "interpenetration_max", r.interpenetration_max);
  exact(s, "drop_max", r.drop_max);
  doc["summary"] = std::move(s);
  if (r.has_reference) {
    OrderedJson c = OrderedJson::object();
    c["poses_identical"] = r.poses_identical;
    exact(c, "translation_delta_max", r.translation_delta_max);
    exact(c, "displacement_max", r.displacement_max);
    c["missing_in_reference"] = r.missing_in_reference;
    c["missing_in_peer"] = r.missing_in_peer;
    doc["reference"] = std::move(c);
  }
  OrderedJson st = OrderedJson::array();
  for (std::size_t i = 0; i < r.stones.size(); ++i) st.push_back(stone_json(r.stones[i], i, peer, r.has_reference ? ref : nullptr));
  doc["stones"] = std::move(st);
  return doc;
}

}  // namespace packoracle
