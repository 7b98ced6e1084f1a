// Unit tests of the exact nester (issue #8, docs/nest.md §7): hand-made instances whose BLF answer
// is derived by hand in the comments (never by re-running the nester).
#include <catch2/catch.hpp>

#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest_json.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;
using certify::Layout;
using certify::LayoutKind;

namespace {

struct ItemSpec {
  Polygon shape;
  long demand = 1;
  std::vector<long> rot = {0};
};

Layout instance(LayoutKind kind, const std::vector<ItemSpec>& items, const Polygon* sheet, const Rational& strip_h = 0) {
  Layout L;
  L.name = "t";
  L.format = "packoracle";
  L.kind = kind;
  for (size_t i = 0; i < items.size(); ++i) {
    certify::ItemType t;
    t.id = std::to_string(i);
    t.shape = items[i].shape;
    t.demand = items[i].demand;
    std::vector<Rational> r;
    for (long a : items[i].rot) r.push_back(a);
    t.orientations = r;
    L.items.push_back(t);
  }
  if (kind == LayoutKind::strip) {
    L.strip_height = strip_h;
    certify::Container c;
    c.id = "strip";
    c.shape = rect(0, 0, 1, 1);  // ignored by nest: the strip is [0, ∞) × [0, H]
    L.containers.push_back(c);
  } else {
    certify::Container c;
    c.id = "sheet";
    c.shape = *sheet;
    L.containers.push_back(c);
  }
  return L;
}

Rational R(long p, long q = 1) { return ratio(p, q); }

}  // namespace

TEST_CASE("nest: exact-width slot only the closed F finds", "[nest]") {
  // sheet [0,5]×[0,3]; two 2×2 squares go to (0,0) and (2,0) (yx rule); the 1×2 bar then has
  // F = the segment x = 4, 0 ≤ y ≤ 1 (a slot of exactly its width) plus the face above the squares
  // (y ≥ 2 is impossible: 2 + 2 > 3 ... the bar is 2 tall, so y ≤ 1): F = {4} × [0,1], p* = (4,0), dim 1.
  const Polygon sheet = rect(0, 0, 5, 3);
  const Layout L = instance(LayoutKind::sheet, {{rect(0, 0, 2, 2), 2}, {rect(0, 0, 1, 2), 1}}, &sheet);
  const nest::NestResult r = nest::nest(L, {});
  REQUIRE(r.placements.size() == 3);
  CHECK(r.placements[0].translation == P(0, 0));
  CHECK(r.placements[1].translation == P(2, 0));
  CHECK(r.placements[2].translation == P(4, 0));
  CHECK(r.placements[2].dimension == 1);
  CHECK(r.unplaced.empty());
  CHECK(r.utilization == R(10, 15));
  CHECK(r.report.verdict == certify::Verdict::feasible);
  // the regularized peer loses the slot: no 2D room for the bar
  FeasibleProblem pr{sheet, {rect(0, 0, 2, 2), rect(2, 0, 4, 2)}, rect(0, 0, 1, 2), 0};
  CHECK_FALSE(packoracle::detail::feasible_set_regularized(pr).bottom_left.has_value());
}

TEST_CASE("nest: exact-fit pocket (a point of F)", "[nest]") {
  // sheet [0,5]×[0,2]: squares at (0,0), (2,0); the 1×2 bar fits only at the point (4,0); U = 1.
  const Polygon sheet = rect(0, 0, 5, 2);
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 2, 2), 2}, {rect(0, 0, 1, 2), 1}}, &sheet), {});
  REQUIRE(r.placements.size() == 3);
  CHECK(r.placements[2].translation == P(4, 0));
  CHECK(r.placements[2].dimension == 0);
  CHECK(r.utilization == 1);
}

TEST_CASE("nest: part-in-part into an exact hole, U counts the hole once", "[nest]") {
  // host 6×6 with the hole [2,4]² (area 32) fills the 6×6 sheet (only p = (0,0)); the 2×2 square's
  // only placement is the hole itself: F = {(2,2)}. U = (32 + 4)/36 = 1 (40/36 if the hole counted twice).
  const Polygon sheet = rect(0, 0, 6, 6);
  const Polygon host = make_polygon({P(0, 0), P(6, 0), P(6, 6), P(0, 6)}, {{P(2, 2), P(2, 4), P(4, 4), P(4, 2)}});
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{host, 1}, {rect(0, 0, 2, 2), 1}}, &sheet), {});
  REQUIRE(r.placements.size() == 2);
  CHECK(r.placements[0].translation == P(0, 0));
  CHECK(r.placements[1].translation == P(2, 2));
  CHECK(r.placements[1].dimension == 0);
  CHECK(r.placed_area == 36);
  CHECK(r.utilization == 1);
}

TEST_CASE("nest: strip length and density as exact p/q", "[nest]") {
  // H = 3, rule xy. A = 2×3 at (0,0); B = 4/3 × 2 at x = 2, y = 0; C = 1×1: at x = 2 the only y is 2
  // (B's top), so p* = (2,2). Strip length = max(2, 10/3, 3) = 10/3; area 6 + 8/3 + 1 = 29/3;
  // density = (29/3) / (10/3 · 3) = 29/30.
  const Polygon b = make_polygon({P(0, 0), P("4/3", "0"), P("4/3", "2"), P(0, 2)}, {});
  const nest::NestResult r = nest::nest(instance(LayoutKind::strip, {{rect(0, 0, 2, 3)}, {b}, {rect(0, 0, 1, 1)}}, nullptr, 3), {});
  REQUIRE(r.placements.size() == 3);
  CHECK(r.placements[1].translation == P(2, 0));
  CHECK(r.placements[2].translation == P(2, 2));
  REQUIRE(r.strip_length);
  CHECK(*r.strip_length == R(10, 3));
  CHECK(*r.density == R(29, 30));
  CHECK(r.rule == nest::Rule::xy);
  CHECK(r.report.verdict == certify::Verdict::feasible);
  // --rule yx overrides: C goes to the lowest y first: y = 0 at x = 10/3, p* = (10/3, 0)
  nest::Options o;
  o.rule = nest::Rule::yx;
  const nest::NestResult s = nest::nest(instance(LayoutKind::strip, {{rect(0, 0, 2, 3)}, {b}, {rect(0, 0, 1, 1)}}, nullptr, 3), o);
  CHECK(s.placements[2].translation == P("10/3", "0"));
  CHECK(*s.strip_length == R(13, 3));
}

TEST_CASE("nest: rotation choice and the tie rule", "[nest]") {
  // sheet 4×4, a 3×3 square at (0,0); the 1×4 bar allowed [90, 0]: rotated by 90 it is [−4,0]×[0,1],
  // lowest at y = 3 (box corner (0,3)); unrotated it fits the slot x = 3 (corner (3,0)); yx: (3,0) wins.
  const Polygon sheet = rect(0, 0, 4, 4);
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 3, 3)}, {rect(0, 0, 1, 4), 1, {90, 0}}}, &sheet), {});
  REQUIRE(r.placements.size() == 2);
  CHECK(r.placements[1].rotation_deg == 0);
  CHECK(r.placements[1].translation == P(3, 0));
  // a square allowed [90, 0, 180]: every rotation reaches the same box corner (0,0): the first
  // allowed rotation (90) wins; rotated by 90 the square is [−2,0]×[0,2], so the translation is (2,0)
  const nest::NestResult t = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 2, 2), 1, {90, 0, 180}}}, &sheet), {});
  REQUIRE(t.placements.size() == 1);
  CHECK(t.placements[0].rotation_deg == 90);
  CHECK(t.placements[0].translation == P(2, 0));
}

TEST_CASE("nest: oversubscribed sheet places what fits", "[nest]") {
  const Polygon sheet = rect(0, 0, 3, 2);
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 2, 2), 2}, {rect(0, 0, 1, 1), 3}}, &sheet), {});
  // 2×2 at (0,0); the second 2×2 fits nowhere; 1×1 at (2,0) and (2,1); the third 1×1 fits nowhere
  CHECK(r.placements.size() == 3);
  REQUIRE(r.unplaced.size() == 2);
  CHECK(r.unplaced[0].item == 0);
  CHECK(r.unplaced[1].item == 1);
  CHECK(r.unplaced[0].reason == nest::UnplacedReason::no_fit);
  CHECK(r.complete);
  CHECK(r.utilization == 1);
  CHECK(r.layout.items[0].demand == 1);  // the certified layout's demand = copies placed
}

TEST_CASE("nest: bins open a new bin when a part fits no open bin", "[nest]") {
  const Polygon bin = rect(0, 0, 3, 2);
  Layout L = instance(LayoutKind::sheet, {{rect(0, 0, 2, 2), 3}, {rect(0, 0, 1, 1), 1}}, &bin);
  L.kind = LayoutKind::bins;
  L.containers[0].id = "0";
  L.containers[0].stock = 2;
  const nest::NestResult r = nest::nest(L, {});
  // bin 0 [0,3]×[0,2]: square at (0,0), the next square fits no open bin -> bin 1; the third: stock
  // exhausted -> unplaced; the 1×1 goes to the first bin that takes it: bin 0 at (2,0)
  REQUIRE(r.bins.size() == 2);
  REQUIRE(r.placements.size() == 3);
  CHECK(r.placements[1].container == 1);
  CHECK(r.placements[2].container == 0);
  CHECK(r.placements[2].translation == P(2, 0));
  CHECK(r.unplaced.size() == 1);
  CHECK(r.utilization == R(9, 12));
}

TEST_CASE("nest: spacing and margin are exact clearances", "[nest]") {
  // sheet [0,4]×[0,1], unit squares, σ = 1: (0,0) and (2,0) (the axis clearance is exact); the
  // third fits nowhere (x ≥ 4 leaves the sheet). With m = 1/2 the sheet is [1/2, 7/2] in x, and
  // y: 1 − 1 < 1: nothing fits in a 1-high sheet; use a 2-high sheet: (1/2, 1/2) and (5/2, 1/2).
  const Polygon sheet = rect(0, 0, 4, 1);
  nest::Options o;
  o.spacing = 1;
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 1, 1), 3}}, &sheet), o);
  REQUIRE(r.placements.size() == 2);
  CHECK(r.placements[0].translation == P(0, 0));
  CHECK(r.placements[1].translation == P(2, 0));
  CHECK(r.report.checks.spacing == certify::CheckStatus::pass);
  const Polygon sheet2 = rect(0, 0, 4, 2);
  o.margin = R(1, 2);
  const nest::NestResult s = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 1, 1), 3}}, &sheet2), o);
  REQUIRE(s.placements.size() == 2);
  CHECK(s.placements[0].translation == P("1/2", "1/2"));
  CHECK(s.placements[1].translation == P("5/2", "1/2"));
  CHECK(s.report.checks.margin == certify::CheckStatus::pass);
}

TEST_CASE("nest: non-quarter angles use an exact rational rotation", "[nest]") {
  const nest::RationalRotation q = nest::rational_rotation(270, 24);
  CHECK(q.exact);
  CHECK(q.cos_t == 0);
  CHECK(q.sin_t == -1);
  const nest::RationalRotation a = nest::rational_rotation(30, 24);
  CHECK_FALSE(a.exact);
  CHECK(a.cos_t * a.cos_t + a.sin_t * a.sin_t == 1);
  CHECK(a.error_bound > 0);
  CHECK(a.error_bound <= Rational(1, 1 << 24));
  // the realised angle is within the bound of 30° (checked in double with a wide margin: 1e-9 rad)
  const double got = std::atan2(to_double(a.sin_t), to_double(a.cos_t));
  CHECK(std::abs(got - M_PI / 6) <= to_double(a.error_bound) + 1e-12);
  // 100° = one quarter turn + 10°
  const nest::RationalRotation b = nest::rational_rotation(100, 24);
  CHECK(std::abs(std::atan2(to_double(b.sin_t), to_double(b.cos_t)) - 100 * M_PI / 180) <= to_double(b.error_bound) + 1e-12);
  // a part allowed only 45°: placed with the exact rotated polygon; the certificate is feasible
  const Polygon sheet = rect(0, 0, 4, 4);
  const nest::NestResult r = nest::nest(instance(LayoutKind::sheet, {{rect(0, 0, 1, 1), 2, {45}}}, &sheet), {});
  REQUIRE(r.placements.size() == 2);
  CHECK_FALSE(r.placements[0].exact_angle);
  CHECK(r.report.verdict == certify::Verdict::feasible);
  CHECK(r.max_angle_error_bound > 0);
}

TEST_CASE("nest: written documents certify feasible when read back", "[nest]") {
  // the layout document and the jagua solution of a strip instance read back through certify's readers
  const std::string path = fixture("nest/strip_small.json");
  const nest::Instance in = nest::read_instance(path, certify::InputFormat::automatic, NumberModel::decimal);
  const nest::NestResult r = nest::nest(in.layout, {});
  CHECK(r.unplaced.empty());
  certify::ReadRequest rq;
  rq.layout_path = "nest-output";
  const std::vector<Layout> back = certify::read_layouts(parse_json_exact(dump(nest::to_layout_document(r, in)), "doc"), rq);
  REQUIRE(back.size() == 1);
  const certify::Report rep = certify::certify(back[0], {});
  CHECK(rep.verdict == certify::Verdict::feasible);
  CHECK(rep.metrics.strip->density == *r.density);
  rq.layout_path = path;
  const std::vector<Layout> jb = certify::read_layouts(parse_json_exact(nest::to_jagua_solution(r, in), "sol"), rq);
  CHECK(certify::certify(jb.at(0), {}).verdict == certify::Verdict::feasible);
}
