// Certify3dReport -> JSON (issue #9; keys in docs/certify3d.md). Formatting only: every figure,
// count and id is a report field.
#include "packoracle/certify3d_json.hpp"

namespace packoracle {

namespace {

OrderedJson id_json(const StoneResult& s) {
  if (s.id_is_number) return OrderedJson::parse(s.id);
  return OrderedJson(s.id);
}
OrderedJson opt_rational(const std::optional<Rational>& x) { return x ? to_json(*x) : OrderedJson(nullptr); }
OrderedJson opt_double(const std::optional<Rational>& x) { return x ? OrderedJson(to_double(*x)) : OrderedJson(nullptr); }

OrderedJson error_json(const Error& e) {
  OrderedJson o = OrderedJson::object();
  o["code"] = to_string(e.code());
  o["message"] = e.message();
  o["vertex"] = e.vertex() ? OrderedJson(*e.vertex()) : OrderedJson(nullptr);
  return o;
}

}  // namespace

OrderedJson to_json(const Certify3dReport& r) {
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = r.feasible ? "feasible" : "infeasible";
  doc["numbers"] = to_string(r.numbers);
  OrderedJson c = OrderedJson::object();
  if (!r.container_is_mesh) {
    c["box"] = to_json(r.container_box);
  } else {
    c["mesh"] = r.container_mesh;
    c["bbox"] = to_json(r.container_box);
  }
  doc["container"] = c;
  OrderedJson stones = OrderedJson::array();
  for (std::size_t i = 0; i < r.stones.size(); ++i) {
    const StoneResult& s = r.stones[i];
    OrderedJson o = OrderedJson::object();
    o["id"] = id_json(s);
    o["valid"] = s.mesh_valid;
    put_exact(o, "volume", s.volume);
    o["inside"] = s.inside;
    o["drop_distance"] = s.mesh_valid ? opt_rational(s.drop_distance) : OrderedJson(nullptr);
    o["drop_distance_double"] = s.mesh_valid ? opt_double(s.drop_distance) : OrderedJson(nullptr);
    o["drop_event"] = s.mesh_valid ? OrderedJson(to_string(s.drop_event)) : OrderedJson(nullptr);
    if (s.drop_against) o["drop_against"] = id_json(r.stones[*s.drop_against]);
    else if (s.drop_against_container) o["drop_against"] = "container";
    else o["drop_against"] = nullptr;
    o["rigid"] = s.rigid;
    if (!s.rigid) {
      OrderedJson d = OrderedJson::object();
      d["status"] = "not_rigid";
      put_exact(d, "orthonormality_deviation", s.orthonormality_deviation);
      put_exact(d, "det_minus_one", s.det_minus_one);
      o["pose"] = d;
    }
    o["mesh"] = s.mesh;
    o["bbox"] = to_json(s.bbox);
    if (s.mesh_error) o["error"] = error_json(*s.mesh_error);
    stones.push_back(std::move(o));
  }
  doc["stones"] = std::move(stones);
  OrderedJson pairs = OrderedJson::array();
  for (const PairResult& p : r.pairs) {
    OrderedJson o = OrderedJson::object();
    o["stones"] = OrderedJson::array({id_json(r.stones[p.a]), id_json(r.stones[p.b])});
    o["relation"] = to_string(p.relation);
    o["intersection_volume"] = p.relation == PairRelation::unchecked ? OrderedJson(nullptr) : to_json(p.intersection_volume);
    o["intersection_volume_double"] =
        p.relation == PairRelation::unchecked ? OrderedJson(nullptr) : OrderedJson(to_double(p.intersection_volume));
    o["witness"] = p.witness ? to_json(*p.witness) : OrderedJson(nullptr);
    pairs.push_back(std::move(o));
  }
  doc["pairs"] = std::move(pairs);
  const Metrics& m = r.metrics;
  OrderedJson mj = OrderedJson::object();
  mj["rho_honest"] = opt_rational(m.rho_honest);
  mj["rho_honest_double"] = opt_double(m.rho_honest);
  mj["rho_container"] = opt_rational(m.rho_container);
  mj["rho_container_double"] = opt_double(m.rho_container);
  mj["rho_bbox"] = opt_rational(m.rho_bbox);
  mj["rho_bbox_double"] = opt_double(m.rho_bbox);
  put_exact(mj, "used_height", m.used_height);
  mj["floor_area"] = to_json(m.floor_area);
  mj["container_volume"] = to_json(m.container_volume);
  mj["volume_sum"] = to_json(m.volume_sum);
  mj["bbox_volume_sum"] = to_json(m.bbox_volume_sum);
  doc["metrics"] = std::move(mj);
  const Certify3dCounts& k = r.counts;
  OrderedJson counts = OrderedJson::object();
  counts["stones"] = k.stones;
  counts["pairs_checked"] = k.pairs_checked;
  counts["overlapping_pairs"] = k.overlapping_pairs;
  counts["touching_pairs"] = k.touching_pairs;
  counts["outside"] = k.outside;
  counts["invalid"] = k.invalid;
  counts["not_rigid"] = k.not_rigid;
  doc["counts"] = std::move(counts);
  return doc;
}

// The summary both 3D packers embed (issue #11 follow-up: one writer for both reports).
OrderedJson certify3d_summary_json(const Certify3dReport& r) {
  OrderedJson o = OrderedJson::object();
  o["verdict"] = r.feasible ? "feasible" : "infeasible";
  o["feasible"] = r.feasible;
  o["stones"] = r.counts.stones;
  o["pairs_checked"] = r.counts.pairs_checked;
  o["overlapping_pairs"] = r.counts.overlapping_pairs;
  o["touching_pairs"] = r.counts.touching_pairs;
  o["outside"] = r.counts.outside;
  o["invalid"] = r.counts.invalid;
  Rational total = 0;
  OrderedJson overlaps = OrderedJson::array();
  for (const PairResult& p : r.pairs) {
    if (p.relation != PairRelation::overlap) continue;
    total += p.intersection_volume;
    OrderedJson e = OrderedJson::object();
    e["a"] = id_json(r.stones[p.a]);
    e["b"] = id_json(r.stones[p.b]);
    put_exact(e, "volume", p.intersection_volume);
    overlaps.push_back(std::move(e));
  }
  put_exact(o, "overlap_volume", total);
  o["overlaps"] = std::move(overlaps);
  OrderedJson outside = OrderedJson::array();
  for (const StoneResult& s : r.stones)
    if (!s.inside) outside.push_back(id_json(s));
  o["outside_stones"] = std::move(outside);
  const Metrics& m = r.metrics;
  put_exact(o, "used_height", m.used_height);
  put_exact(o, "volume_sum", m.volume_sum);
  o["rho_honest"] = opt_rational(m.rho_honest);
  o["rho_honest_double"] = opt_double(m.rho_honest);
  o["rho_bbox"] = opt_rational(m.rho_bbox);
  o["rho_bbox_double"] = opt_double(m.rho_bbox);
  return o;
}

}  // namespace packoracle
