// HeightmapPackResult + its certify3d report -> JSON (issue #11; keys in docs/pack3d.md).
#include "packoracle/pack3d_heightmap_json.hpp"

#include "packoracle/certify3d_json.hpp"
#include "packoracle/scene3d_json.hpp"

namespace packoracle {

namespace {

OrderedJson id_json(const SceneStone& s) {
  if (s.id_is_number) return OrderedJson::parse(s.id);
  return OrderedJson(s.id);
}
void put_q(OrderedJson& o, const char* key, const Rational& x) {
  o[key] = to_json(x);
  o[std::string(key) + "_double"] = to_double(x);
}
void put_opt_q(OrderedJson& o, const char* key, const std::optional<Rational>& x) {
  o[key] = x ? to_json(*x) : OrderedJson(nullptr);
  o[std::string(key) + "_double"] = x ? OrderedJson(to_double(*x)) : OrderedJson(nullptr);
}

OrderedJson orientation_json(const Pose& p, std::size_t index) {
  OrderedJson o = OrderedJson::object();
  o["index"] = index;
  o["kind"] = p.kind == Pose::Kind::identity ? "identity" : p.kind == Pose::Kind::quaternion ? "quaternion" : "matrix";
  if (p.kind == Pose::Kind::quaternion) {
    OrderedJson q = OrderedJson::array();
    for (const Rational& x : p.quaternion) q.push_back(to_json(x));
    o["quaternion"] = std::move(q);
  }
  OrderedJson rows = OrderedJson::array();
  for (const auto& row : p.rotation) rows.push_back(OrderedJson::array({to_json(row[0]), to_json(row[1]), to_json(row[2])}));
  o["matrix"] = std::move(rows);
  return o;
}

}  // namespace

OrderedJson to_json(const HeightmapPackResult& r, const Scene& input, const HeightmapPackOptions& opt,
                    const Certify3dReport& cert) {
  OrderedJson doc = OrderedJson::object();
  doc["command"] = "pack3d heightmap";
  doc["complete"] = r.complete;
  doc["profile"] = to_string(opt.profile);
  put_q(doc, "pitch", opt.pitch);
  put_q(doc, "w_h", opt.w_h);
  put_q(doc, "w_c", opt.w_c);
  doc["max_candidates"] = opt.max_candidates;
  doc["seed"] = opt.seed;
  doc["order"] = to_string(opt.order);
  doc["numbers"] = to_string(input.numbers);
  OrderedJson grid = OrderedJson::object();
  grid["origin"] = OrderedJson::array({to_json(input.box.min.x), to_json(input.box.min.y)});
  grid["columns_x"] = r.columns_x;
  grid["columns_y"] = r.columns_y;
  doc["grid"] = std::move(grid);
  OrderedJson ors = OrderedJson::array();
  for (std::size_t o = 0; o < r.orientations.size(); ++o) ors.push_back(orientation_json(r.orientations[o], o));
  doc["orientations"] = std::move(ors);
  OrderedJson placed = OrderedJson::array();
  for (const HeightmapPlacement& p : r.placed) {
    OrderedJson o = OrderedJson::object();
    o["id"] = id_json(input.stones[p.stone]);
    o["mesh"] = input.stones[p.stone].mesh_text;
    o["orientation"] = p.orientation;
    o["anchor"] = OrderedJson::array({p.ax, p.ay});
    put_q(o, "rest_height", p.z);
    o["in_void"] = p.in_void;
    put_q(o, "score", p.score);
    o["candidates"] = p.candidates;
    o["pose"] = pose_json(p.pose);
    placed.push_back(std::move(o));
  }
  doc["placed"] = std::move(placed);
  OrderedJson unplaced = OrderedJson::array(), untried = OrderedJson::array();
  for (std::size_t s : r.unplaced) unplaced.push_back(id_json(input.stones[s]));
  for (std::size_t s : r.untried) untried.push_back(id_json(input.stones[s]));
  doc["unplaced"] = std::move(unplaced);
  doc["untried"] = std::move(untried);
  put_q(doc, "used_height", cert.metrics.used_height);
  put_opt_q(doc, "rho_honest", cert.metrics.rho_honest);
  put_opt_q(doc, "rho_bbox", cert.metrics.rho_bbox);
  doc["certify3d"] = certify3d_summary_json(cert);
  return doc;
}

}  // namespace packoracle
