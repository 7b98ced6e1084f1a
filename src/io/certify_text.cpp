// Report -> `--format text` summary (issue #9; docs/certify2d.md §6). Doubles are display only;
// the exact figures are printed as "p/q" beside them.
#include <algorithm>
#include <sstream>

#include "packoracle/certify_json.hpp"

namespace packoracle::certify {

namespace {

using packoracle::to_string;  // Rational -> "p/q" (the certify:: overloads hide it)

std::string fmt_double(const Rational& x) {
  std::ostringstream s;
  s.precision(10);
  s << to_double(x);
  return s.str();
}

std::string encl(const Enclosure& e) { return "in [" + to_string(e.lower) + ", " + to_string(e.upper) + "]"; }

// " <label> p/q (~d)" for an exact area, " <label> in [lo, hi]" for an enclosure
std::string area_text(const char* label, const Measure& m) {
  if (const Rational* x = std::get_if<Rational>(&m)) return std::string(" ") + label + " " + to_string(*x) + " (~" + fmt_double(*x) + ")";
  return std::string(" ") + label + " " + encl(std::get<Enclosure>(m));
}

std::string distance_text(const Measure& m) {
  if (const Rational* x = std::get_if<Rational>(&m)) return " distance^2 " + to_string(*x);
  return " distance^2 " + encl(std::get<Enclosure>(m));
}

std::string witness_text(const Point2& w) { return " witness (" + fmt_double(w.x) + ", " + fmt_double(w.y) + ")"; }
std::string item_text(size_t i, const std::string& id) { return " item " + std::to_string(i) + " (id " + id + ")"; }
std::string pair_text(const std::array<size_t, 2>& p) { return " items " + std::to_string(p[0]) + "," + std::to_string(p[1]); }

// sort key of the "worst violations" list: the (upper bound of the) area, -1 without an area
double weight(const Violation& v) {
  const Measure* m = nullptr;
  if (auto* o = std::get_if<OutsideViolation>(&v)) m = &o->area_outside;
  if (auto* h = std::get_if<HoleViolation>(&v)) m = &h->area;
  if (auto* z = std::get_if<ZoneViolation>(&v)) m = &z->area;
  if (auto* o = std::get_if<OverlapViolation>(&v)) m = &o->area;
  if (!m) return -1.0;
  if (const Rational* x = std::get_if<Rational>(m)) return to_double(*x);
  return to_double(std::get<Enclosure>(*m).upper);
}

struct LineWriter {  // one summary line per violation kind
  std::string operator()(const DemandViolation& d) const {
    std::string s = d.rule == DemandRule::exact ? " (id " + d.item_id + ")" : "";
    return s + " placed " + std::to_string(d.placed) + " demand " + std::to_string(d.required);
  }
  std::string operator()(const StockViolation& s) const {
    return " bin " + s.bin_id + " used " + std::to_string(s.used) + " stock " + std::to_string(s.stock);
  }
  std::string operator()(const OrientationViolation& o) const { return item_text(o.item, o.item_id) + " rotation " + to_string(o.rotation); }
  std::string operator()(const OutsideViolation& o) const {
    return item_text(o.item, o.item_id) + area_text("area outside", o.area_outside) + witness_text(o.witness);
  }
  std::string operator()(const HoleViolation& h) const { return item_text(h.item, h.item_id) + area_text("area", h.area) + witness_text(h.witness); }
  std::string operator()(const ZoneViolation& z) const { return item_text(z.item, z.item_id) + area_text("area", z.area) + witness_text(z.witness); }
  std::string operator()(const MarginViolation& m) const { return item_text(m.item, m.item_id) + distance_text(m.distance2); }
  std::string operator()(const OverlapViolation& o) const { return pair_text(o.items) + area_text("area", o.area) + witness_text(o.witness); }
  std::string operator()(const TouchingViolation& t) const { return pair_text(t.items); }
  std::string operator()(const ClearanceViolation& c) const { return pair_text(c.items) + distance_text(c.distance2); }
};

}  // namespace

std::string text_summary(const Report& r) {
  std::ostringstream s;
  const Metrics& m = r.metrics;
  s << "verdict: " << to_string(r.verdict) << "\n";
  if (!r.layout_name.empty()) s << "layout: " << r.layout_name << " (" << r.format << ")\n";
  s << "placements: " << m.placed_count << ", candidate pairs: " << r.candidate_pairs << "\n";
  const Checks& k = r.checks;
  const std::pair<const char*, CheckStatus> checks[] = {
      {"shapes_valid", k.shapes_valid}, {"demand", k.demand},   {"orientation", k.orientation},
      {"containment", k.containment},   {"holes", k.holes},     {"quality_zones", k.quality_zones},
      {"overlap", k.overlap},           {"touching", k.touching}, {"spacing", k.spacing},
      {"margin", k.margin}};
  s << "checks:";
  for (const auto& [name, st] : checks) s << " " << name << "=" << to_string(st);
  s << "\n";
  const Rational* mo = std::get_if<Rational>(&m.max_overlap_area);
  s << "overlapping pairs: " << r.overlapping_pairs << " (max area "
    << (mo ? to_string(*mo) : encl(std::get<Enclosure>(m.max_overlap_area))) << ")\n";
  s << "outside container: " << r.container_violations << ", in holes: " << r.hole_violations
    << ", quality zones: " << r.zone_violations << "\n";
  s << "touching pairs: " << r.touching_pairs << ", undecided checks: " << r.undecided_checks << "\n";
  // worst violations: by area (overlap/outside/hole/zone), then the rest in order
  std::vector<const Violation*> vs;
  for (const Violation& v : r.violations) vs.push_back(&v);
  std::stable_sort(vs.begin(), vs.end(), [](auto* a, auto* b) { return weight(*a) > weight(*b); });
  if (!vs.empty()) s << "worst violations (" << vs.size() << " in all):\n";
  for (size_t i = 0; i < vs.size() && i < 10; ++i)
    s << "  " << to_string(kind_of(*vs[i])) << std::visit(LineWriter{}, *vs[i]) << "\n";
  for (const Undecided& u : r.undecided) s << "  undecided " << to_string(u.check) << ": " << u.reason << "\n";
  s << "metrics: placed area " << to_string(m.placed_area) << " (~" << fmt_double(m.placed_area) << "), utilization ~"
    << fmt_double(m.utilization);
  if (m.strip) s << ", density ~" << fmt_double(m.strip->density) << ", strip length " << to_string(m.strip->length);
  s << "\n";
  for (const ClaimCheck& c : r.claims) {
    s << "claim " << c.name << ": claimed ";
    if (c.exact_value) {
      s << OrderedJson(to_double(*c.claimed_value)).dump() << ", exact ~" << fmt_double(*c.exact_value);
    } else {
      s << (c.text.find('/') == std::string::npos ? OrderedJson(*c.claimed_count) : OrderedJson(c.text)).dump() << ", exact "
        << *c.exact_count;
    }
    s << ", agrees to the digits given: " << (c.agrees ? "yes" : "NO") << "\n";
  }
  return s.str();
}

}  // namespace packoracle::certify
