// JSON writer of diff2d::DiffResult (issue #8): the one writer of the `diff nfp` / `diff ifp` body.
#include "packoracle/diff_json.hpp"

#include <cmath>
#include <sstream>

namespace packoracle {

namespace {

OrderedJson point_or_null(const std::optional<Point2>& p) { return p ? to_json(*p) : OrderedJson(nullptr); }

OrderedJson part_json(const diff2d::DiffPart& p, const char* evidence_key) {
  Region r = p.region;
  canonicalize(r);
  OrderedJson o = OrderedJson::object();
  o["region"] = to_json(r);
  put_exact(o, "area", p.area);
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


namespace {
std::string pt(const Point2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }
}  // namespace

OrderedJson to_json(const diff2d::LayoutDiff& d) {
  OrderedJson steps = OrderedJson::array();
  for (size_t k = 0; k < d.steps.size(); ++k) {
    const diff2d::LayoutStep& s = d.steps[k];
    OrderedJson o = OrderedJson::object();
    o["step"] = k;
    o["position"] = to_json(s.position);
    o["in_feasible"] = s.in_feasible;
    o["position_dimension"] = s.in_feasible ? OrderedJson(s.position_dimension) : OrderedJson(nullptr);
    OrderedJson v = OrderedJson::object();
    v["outside_sheet"] = s.outside_sheet;
    v["overlaps"] = s.overlaps;
    put_exact(v, "overlap_area", s.overlap_area);
    o["violations"] = std::move(v);
    o["distance2_to_feasible"] = s.distance2 ? to_json(*s.distance2) : OrderedJson(nullptr);
    o["distance_to_feasible_double"] = s.distance2 ? OrderedJson(std::sqrt(to_double(*s.distance2))) : OrderedJson(nullptr);
    o["bottom_left"] = s.bottom_left ? to_json(*s.bottom_left) : OrderedJson(nullptr);
    o["bottom_left_dimension"] = s.bottom_left ? OrderedJson(s.bottom_left_dimension) : OrderedJson(nullptr);
    o["is_bottom_left"] = s.is_bottom_left;
    o["displacement"] = s.displacement ? to_json(*s.displacement) : OrderedJson(nullptr);
    o["displacement_double"] = s.displacement ? OrderedJson::array({to_double(s.displacement->x), to_double(s.displacement->y)})
                                              : OrderedJson(nullptr);
    steps.push_back(std::move(o));
  }
  OrderedJson sum = OrderedJson::object();
  sum["steps"] = d.steps.size();
  sum["steps_outside_feasible"] = d.steps_outside_f;
  sum["steps_not_bottom_left"] = d.steps_not_bottom_left;
  put_exact(sum, "layout_utilization", d.layout_area / d.sheet_area);
  OrderedJson ex = OrderedJson::object();
  size_t placed = 0;
  OrderedJson pos = OrderedJson::array();
  for (const auto& p : d.exact_positions) {
    placed += p.has_value();
    pos.push_back(p ? to_json(*p) : OrderedJson(nullptr));
  }
  ex["placed"] = placed;
  put_exact(ex, "utilization", d.exact_placed_area / d.sheet_area);
  ex["positions"] = std::move(pos);
  OrderedJson o = OrderedJson::object();
  o["summary"] = std::move(sum);
  o["exact_rule"] = std::move(ex);
  o["steps"] = std::move(steps);
  return o;
}

std::string to_text(const diff2d::LayoutDiff& d) {
  std::ostringstream out;
  for (size_t k = 0; k < d.steps.size(); ++k) {
    const diff2d::LayoutStep& s = d.steps[k];
    out << "step " << k << " at " << pt(s.position) << ": ";
    if (s.in_feasible) {
      out << "in F (dimension " << s.position_dimension << ")";
    } else {
      out << "NOT in F:";
      if (s.outside_sheet) out << " outside the sheet";
      for (size_t j : s.overlaps) out << " overlaps part " << j;
      out << " (overlap area " << to_string(s.overlap_area) << " ≈ " << to_double(s.overlap_area) << ")";
      if (s.distance2) out << ", distance to F ≈ " << std::sqrt(to_double(*s.distance2)) << " (squared " << to_string(*s.distance2) << ")";
      else out << ", F is empty";
    }
    if (s.is_bottom_left) out << "; bottom-left";
    else if (s.bottom_left)
      out << "; p* = " << pt(*s.bottom_left) << " (dimension " << s.bottom_left_dimension << "), displacement "
          << pt(*s.displacement);
    out << "\n";
  }
  size_t placed = 0;
  for (const auto& p : d.exact_positions) placed += p.has_value();
  out << d.steps.size() << " steps, " << d.steps_outside_f << " outside F, " << d.steps_not_bottom_left
      << " not at the bottom-left point; layout utilization " << to_double(d.layout_area / d.sheet_area)
      << "; exact rule on the same sequence: " << placed << " placed, utilization "
      << to_double(d.exact_placed_area / d.sheet_area) << " (" << to_string(d.exact_placed_area / d.sheet_area) << ")\n";
  return out.str();
}

}  // namespace packoracle
