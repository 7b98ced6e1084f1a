// JSON writer of diff2d::DiffResult (issue #8): the one writer of the `diff nfp` / `diff ifp` body.
#include "packoracle/diff_json.hpp"

namespace packoracle {

namespace {

OrderedJson point_or_null(const std::optional<Point2>& p) { return p ? to_json(*p) : OrderedJson(nullptr); }

OrderedJson part_json(const diff2d::DiffPart& p, const char* evidence_key) {
  Region r = p.region;
  canonicalize(r);
  OrderedJson o = OrderedJson::object();
  o["region"] = to_json(r);
  o["area"] = to_json(p.area);
  o["area_double"] = to_double(p.area);
  o["witness"] = point_or_null(p.witness);
  if (evidence_key) o[evidence_key] = point_or_null(p.evidence);
  return o;
}

}  // namespace

OrderedJson to_json(const diff2d::DiffResult& r, const char* evidence_key_free, const char* evidence_key_blocked) {
  OrderedJson o = OrderedJson::object();
  o["equal"] = r.equal;
  o["false_free"] = part_json(r.false_free, evidence_key_free);
  o["false_blocked"] = part_json(r.false_blocked, evidence_key_blocked);
  Region lost;
  lost.edges = r.lost_edges;
  lost.points = r.lost_points;
  canonicalize(lost);
  const OrderedJson l = to_json(lost);
  OrderedJson lj = OrderedJson::object();
  lj["edges"] = l["edges"];
  lj["points"] = l["points"];
  o["lost"] = std::move(lj);
  o["interpretation"] = r.interpretation == diff2d::Interpretation::open ? "open" : "closed";
  return o;
}

}  // namespace packoracle
