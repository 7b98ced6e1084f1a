// The typed Report (issue #9 "typed results first"): a layout built in code, its violations read
// as values (kind, item indices, exact areas / enclosures, witnesses), and the JSON writer's key
// order. Expected figures are derived by hand in the comments, not by the certifier.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;
using packoracle::test::P;
using packoracle::test::Q;
using packoracle::test::rect;

namespace {

// A W×H strip with one item type "u" (unit square, `demand` copies) placed at (x, y, rotation).
Layout unit_strip(long W, long H, long demand, const std::vector<std::array<const char*, 3>>& at) {
  Layout L;
  L.name = "typed";
  L.format = "packoracle";
  L.kind = LayoutKind::strip;
  L.strip_width = Rational(W);
  L.strip_height = Rational(H);
  Container c;
  c.id = "strip";
  c.shape = rect(0, 0, W, H);
  c.is_rectangle = true;
  L.containers.push_back(c);
  ItemType u;
  u.id = "u";
  u.shape = rect(0, 0, 1, 1);
  u.demand = demand;
  L.items.push_back(u);
  for (const auto& a : at) {
    Placement p;
    p.item = 0;
    p.translation = P(a[0], a[1]);
    p.rotation_deg = Q(a[2]);
    L.placements.push_back(p);
  }
  return L;
}

std::vector<std::string> keys(const OrderedJson& o) {
  std::vector<std::string> k;
  for (auto it = o.begin(); it != o.end(); ++it) k.push_back(it.key());
  return k;
}

}  // namespace

TEST_CASE("typed report: demand and exact overlap as values", "[certify][report]") {
  // squares [0,1]² and [1/2,3/2]×[1/4,5/4]: overlap [1/2,1]×[1/4,1], area 1/2·3/4 = 3/8; demand 3, placed 2
  const Report r = certify::certify(unit_strip(10, 10, 3, {{"0", "0", "0"}, {"1/2", "1/4", "0"}}), Options{});
  CHECK(r.verdict == Verdict::infeasible);
  REQUIRE(r.violations.size() == 2);
  REQUIRE(kind_of(r.violations[0]) == ViolationKind::demand);  // demand is checked before the pairs
  const auto& d = std::get<DemandViolation>(r.violations[0]);
  CHECK(d.item_id == "u");
  CHECK(d.required == 3);
  CHECK(d.placed == 2);
  CHECK(d.missing());
  REQUIRE(kind_of(r.violations[1]) == ViolationKind::overlap);
  const auto& o = std::get<OverlapViolation>(r.violations[1]);
  CHECK(o.items == std::array<size_t, 2>{0, 1});
  CHECK(o.item_ids == std::array<std::string, 2>{"u", "u"});
  REQUIRE(std::holds_alternative<Rational>(o.area));
  CHECK(std::get<Rational>(o.area) == Q("3/8"));
  // the witness lies strictly inside the hand-derived overlap rectangle
  CHECK(o.witness.x > Q("1/2"));
  CHECK(o.witness.x < 1);
  CHECK(o.witness.y > Q("1/4"));
  CHECK(o.witness.y < 1);
  CHECK(r.checks.demand == CheckStatus::fail);
  CHECK(r.checks.overlap == CheckStatus::fail);
  CHECK(r.checks.containment == CheckStatus::pass);
  CHECK(r.checks.touching == CheckStatus::allowed);
  CHECK(r.checks.spacing == CheckStatus::not_requested);
  CHECK(r.overlapping_pairs == 1);
  CHECK(r.candidate_pairs == 1);
  CHECK(r.undecided.empty());
  CHECK(r.inexact_rotations.empty());
  // metrics: placed area 2, container 100, union 2 − 3/8
  CHECK(r.metrics.placed_area == 2);
  CHECK(r.metrics.utilization == Q("1/50"));
  REQUIRE(r.metrics.strip);
  CHECK(r.metrics.strip->density == Q("1/50"));
  CHECK(r.metrics.strip->used_length == Q("3/2"));
  CHECK(std::get<Rational>(r.metrics.max_overlap_area) == Q("3/8"));
  REQUIRE(r.metrics.union_area);
  CHECK(std::get<Rational>(*r.metrics.union_area) == Q("13/8"));
  CHECK(r.metrics.contained_count == 2);

  // the JSON writer: the documented keys in their order, the exact values as "p/q"
  const OrderedJson j = to_json(r);
  CHECK(keys(j) == std::vector<std::string>{"verdict", "layout", "format", "options", "checks", "violations", "undecided",
                                            "inexact_rotations", "touching_pairs", "counts", "metrics", "claims"});
  CHECK(j["checks"].dump() ==
        R"({"shapes_valid":"pass","demand":"fail","orientation":"pass","containment":"pass","holes":"pass",)"
        R"("quality_zones":"pass","overlap":"fail","touching":"allowed","spacing":"not_requested","margin":"not_requested"})");
  CHECK(j["violations"][0].dump() == R"({"kind":"demand","item_id":"u","demand":3,"placed":2,"problem":"missing"})");
  const OrderedJson& v = j["violations"][1];
  CHECK(keys(v) == std::vector<std::string>{"kind", "items", "item_ids", "area", "area_double", "witness", "witness_double"});
  CHECK(v["area"] == "3/8");
  CHECK(v["area_double"] == 0.375);
  CHECK(v["witness"][0] == to_string(o.witness.x));
}

TEST_CASE("typed report: a 45-degree item half outside has an area enclosure", "[certify][report][rotation]") {
  // unit square rotated 45° about its origin, translated to (0, 5): a diamond with its vertical
  // diagonal on x = 0, so exactly half of it (area 1/2) lies left of the strip
  const Report r = certify::certify(unit_strip(10, 10, 1, {{"0", "5", "45"}}), Options{});
  CHECK(r.verdict == Verdict::infeasible);
  REQUIRE(r.inexact_rotations.size() == 1);
  CHECK(r.inexact_rotations[0].item == 0);
  CHECK(r.inexact_rotations[0].rotation == 45);
  CHECK(r.inexact_rotations[0].displacement_bound > 0);
  CHECK(r.inexact_rotations[0].displacement_bound < Q("1/1000000000000"));
  REQUIRE(r.violations.size() == 1);
  REQUIRE(kind_of(r.violations[0]) == ViolationKind::outside_container);
  const auto& o = std::get<OutsideViolation>(r.violations[0]);
  CHECK(o.item == 0);
  CHECK(!o.bin);  // a strip, not bins
  REQUIRE(std::holds_alternative<Enclosure>(o.area_outside));
  const Enclosure& e = std::get<Enclosure>(o.area_outside);
  CHECK(e.lower <= Q("1/2"));
  CHECK(e.upper >= Q("1/2"));
  CHECK(e.upper - e.lower < Q("1/1000000"));
  // the witness: x < 0 and inside the true diamond |x| + |y − 5 − h| < h, h = √2/2 ∈ [hl, hu]
  const Rational hl = Q("0.70710678"), hu = Q("0.70710679");
  CHECK(o.witness.x < 0);
  CHECK(abs(o.witness.x) + abs(o.witness.y - 5 - hl) + (hu - hl) < hl);
  CHECK(r.checks.containment == CheckStatus::fail);
  // the writer prints the enclosure, never a bare p/q, for an inexact item
  const OrderedJson v = to_json(r)["violations"][0];
  CHECK(keys(v) == std::vector<std::string>{"kind", "item", "item_id", "area_outside_enclosure", "witness", "witness_double"});
  CHECK(v["area_outside_enclosure"]["lower"] == to_string(e.lower));
}

TEST_CASE("typed report: an undecided overlap record with a clearance enclosure", "[certify][report][rotation]") {
  // the 45° diamond at (2, 2) has its lowest vertex exactly at (2, 2), on the top edge of the
  // square [2,3]×[1,2]: the true clearance is 0 and interiors are disjoint, but cos/sin are
  // enclosed, so the pair is undecided (never a guess)
  const Report r = certify::certify(unit_strip(10, 10, 2, {{"2", "2", "45"}, {"2", "1", "0"}}), Options{});
  CHECK(r.verdict == Verdict::undecided);
  CHECK(r.violations.empty());
  REQUIRE(r.undecided.size() == 1);
  const Undecided& u = r.undecided[0];
  CHECK(u.check == UndecidedCheck::overlap);
  CHECK(u.items == std::vector<size_t>{0, 1});
  CHECK(u.band > 0);
  REQUIRE(u.clearance2);
  CHECK(u.clearance2->lower == 0);  // the true clearance² 0 is enclosed
  CHECK(u.clearance2->upper > 0);
  CHECK(r.checks.overlap == CheckStatus::undecided);
  CHECK(r.undecided_checks == 1);
}
