// Boundary mode of the exact nester (§1.6; issue #8; docs/nest.md §9): hand-derived rim-contact
// scores and placements, and the exact comparison of sums of square roots.
#include <catch2/catch.hpp>

#include <cmath>

#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/nest.hpp"
#include "src/nest2d/nest_boundary.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;
using certify::Layout;
using certify::LayoutKind;
using nest::detail::SqrtSum;

namespace {

Layout sheet_instance(const Polygon& sheet, const std::vector<std::pair<Polygon, long>>& items, std::vector<Rational> rots = {0}) {
  Layout L;
  L.name = "b";
  L.format = "packoracle";
  L.kind = LayoutKind::sheet;
  for (size_t i = 0; i < items.size(); ++i) {
    certify::ItemType t;
    t.id = std::to_string(i);
    t.shape = items[i].first;
    t.demand = items[i].second;
    t.orientations = rots;
    L.items.push_back(t);
  }
  certify::Container c;
  c.id = "sheet";
  c.shape = sheet;
  L.containers.push_back(c);
  return L;
}

nest::Options boundary(const Rational& kappa = ratio(1, 4)) {
  nest::Options o;
  o.mode = nest::Mode::boundary;
  o.kappa = kappa;
  return o;
}

SqrtSum S(std::initializer_list<std::pair<long, Rational>> t) {
  SqrtSum s;
  for (const auto& [c, r] : t) s.add(c, r);
  return s;
}

// A 1 × 2 strip floor [0,6]×[0,2] with a unit pocket [2,3]×[2,3] on top.
Polygon notch_sheet() {
  return make_polygon({P(0, 0), P(6, 0), P(6, 2), P(3, 2), P(3, 3), P(2, 3), P(2, 2), P(0, 2)}, {});
}

}  // namespace

TEST_CASE("boundary: exact sign of sums of square roots", "[nest][boundary]") {
  CHECK(S({{1, 2}, {1, 3}, {-1, ratio(49, 5)}}).sign() == 1);  // 3.1463 > 3.1305
  CHECK(S({{1, 8}, {-2, 2}}).sign() == 0);                       // √8 = 2√2 exactly (CORE)
  CHECK(S({{1, 4}, {-2, 1}}).sign() == 0);                       // rational fast path
  CHECK(S({{-1, 2}, {-1, 3}}).sign() == -1);
  // √(n²+1) < n + 1/(2n) by about 1/(8n³) = 1.25e-19 for n = 10⁶: binary64 cannot see it
  const Rational n = 1000000;
  SqrtSum s;
  s.add(1, n * n + 1);
  s.add(-(n + 1 / (2 * n)), 1);
  CHECK(std::sqrt(1e12 + 1) == 1e6 + 1 / 2e6);  // the float comparison says "equal"
  CHECK(s.sign() == -1);
}

TEST_CASE("boundary: rim contact, occupancy and score by hand", "[nest][boundary]") {
  const nest::detail::Rim rim = nest::detail::make_rim(notch_sheet());
  REQUIRE(rim.edges.size() == 8u);
  CHECK(nest::detail::rim_length(rim).sign() == 1);
  CHECK((nest::detail::rim_length(rim) - S({{18, 1}})).sign() == 0);  // P = 18
  // the unit square in the pocket touches three rim edges over length 1 each: c = 3
  const auto pocket = nest::detail::rim_contact(rim, rect(2, 2, 3, 3));
  nest::detail::Occupancy occ;
  const auto s0 = nest::detail::boundary_score(rim, occ, pocket);
  CHECK((s0.contact - S({{3, 1}})).sign() == 0);
  CHECK((s0.score - S({{3, 1}})).sign() == 0);
  // the pocket mouth (2,1): its top edge meets the rim only in points: c = 0
  CHECK(nest::detail::boundary_score(rim, occ, nest::detail::rim_contact(rim, rect(2, 1, 3, 2))).contact.sign() == 0);
  // the floor corner (0,0): bottom 1 + left 1
  const auto corner = nest::detail::rim_contact(rim, rect(0, 0, 1, 1));
  CHECK((nest::detail::boundary_score(rim, occ, corner).contact - S({{2, 1}})).sign() == 0);
  // O after the pocket square: the same candidate again scores 3 − 2·3 = −3; a half-overlapping
  // floor piece [1/2, 3/2] after [0,1]: c = 1 + 1/2... bottom only: c = 1, overlap 1/2, score 0
  nest::detail::occupy(occ, pocket);
  CHECK((nest::detail::boundary_score(rim, occ, pocket).score - S({{-3, 1}})).sign() == 0);
  nest::detail::occupy(occ, nest::detail::rim_contact(rim, rect(0, 0, 1, 1)));
  const auto half = nest::detail::boundary_score(rim, occ, nest::detail::rim_contact(rim, make_polygon({{ratio(1, 2), 0}, {ratio(3, 2), 0}, {ratio(3, 2), 1}, {ratio(1, 2), 1}}, {})));
  CHECK((half.contact - S({{1, 1}})).sign() == 0);
  CHECK(half.score.sign() == 0);
  CHECK_FALSE(nest::detail::rim_full(rim, occ));
  // a square that fills its whole sheet occupies the rim completely
  const nest::detail::Rim r2 = nest::detail::make_rim(rect(0, 0, 1, 1));
  nest::detail::Occupancy o2;
  nest::detail::occupy(o2, nest::detail::rim_contact(r2, rect(0, 0, 1, 1)));
  CHECK(nest::detail::rim_full(r2, o2));
}

TEST_CASE("boundary: a square into the notch (more rim contact than bottom-left)", "[nest][boundary]") {
  // F of the unit square = [0,5]×[0,1] ∪ the segment {2}×[1,2] (the pocket, exactly its width).
  // Vertices and contacts: (0,0) 2, (5,0) 2, (0,1) 2, (5,1) 2, (2,1) 0, (2,2) 3 (pocket: left,
  // right, top). Bottom-left: (0,0). Boundary: (2,2) with c = 3 ≥ κ·min(4, 18) = 1. The second
  // square: every corner scores 2 (the pocket is taken), the tie goes to the least (y, x): (0,0).
  const Layout L = sheet_instance(notch_sheet(), {{rect(0, 0, 1, 1), 2}});
  const nest::NestResult bl = nest::nest(L, {});
  REQUIRE(bl.placements.size() == 2u);
  CHECK(bl.placements[0].translation == P(0, 0));
  const nest::NestResult b = nest::nest(L, boundary());
  REQUIRE(b.placements.size() == 2u);
  CHECK(b.placements[0].translation == P(2, 2));
  CHECK(b.placements[0].by_boundary);
  CHECK(b.placements[0].dimension == 1);  // the end of the slot segment
  CHECK(b.placements[1].translation == P(0, 0));
  CHECK(b.placements[1].by_boundary);
  CHECK(b.report.verdict == certify::Verdict::feasible);
  CHECK(b.stats.boundary_placements == 2);
  CHECK(b.stats.boundary_fallbacks == 0);
  // κ = 1: the threshold is min(4, 18) = 4 > 3, so the pocket is refused and bottom-left is used
  const nest::NestResult k1 = nest::nest(L, boundary(1));
  CHECK(k1.placements[0].translation == P(0, 0));
  CHECK_FALSE(k1.placements[0].by_boundary);
  CHECK(k1.stats.boundary_fallbacks == 2);
}

TEST_CASE("boundary: a diagonal rim (contact 1 + sqrt 2 against 2, compared exactly)", "[nest][boundary]") {
  // sheet: the triangle (0,0),(4,0),(0,4); part: the right triangle (0,0),(1,0),(0,1).
  // F = the triangle (0,0),(3,0),(0,3). Contacts: (0,0): legs 1 + 1 = 2; (3,0): bottom 1 plus the
  // hypotenuse (4,0)–(3,1) on the rim x + y = 4: 1 + √2; (0,3): 1 + √2 too. 1 + √2 > 2; the tie
  // between (3,0) and (0,3) goes to the least y: (3,0). Bottom-left: (0,0).
  const Polygon sheet = make_polygon({P(0, 0), P(4, 0), P(0, 4)}, {});
  const Polygon tri = make_polygon({P(0, 0), P(1, 0), P(0, 1)}, {});
  const Layout L = sheet_instance(sheet, {{tri, 1}});
  CHECK(nest::nest(L, {}).placements.at(0).translation == P(0, 0));
  const nest::NestResult b = nest::nest(L, boundary());
  REQUIRE(b.placements.size() == 1u);
  CHECK(b.placements[0].translation == P(3, 0));
  CHECK(b.placements[0].by_boundary);
  CHECK(b.placements[0].dimension == 2);  // a vertex of F's face
}

TEST_CASE("boundary: rotation tie rule and the rim-full early-out", "[nest][boundary]") {
  // a 2×1 bar on the sheet [0,2]×[0,1] allowed [90, 0]: 90° does not fit, 0° fills the sheet:
  // contact 6 = P. After it the rim is full: the next part (a unit square, which no longer fits)
  // skips the scoring.
  const Layout L = sheet_instance(rect(0, 0, 2, 1), {{rect(0, 0, 2, 1), 1}, {make_polygon({P(0, 0), {ratio(1, 2), 0}, {ratio(1, 2), ratio(1, 2)}, {0, ratio(1, 2)}}, {}), 1}}, {90, 0});
  const nest::NestResult b = nest::nest(L, boundary());
  REQUIRE(b.placements.size() == 1u);
  CHECK(b.placements[0].rotation_deg == 0);
  CHECK(b.stats.rim_full_skips == 1);
  REQUIRE(b.unplaced.size() == 1u);
  // two orientations with the same placed square at the same box corner: the first allowed wins
  const Layout Q = sheet_instance(rect(0, 0, 3, 3), {{rect(0, 0, 1, 1), 1}}, {180, 0});
  const nest::NestResult q = nest::nest(Q, boundary());
  REQUIRE(q.placements.size() == 1u);
  CHECK(q.placements[0].rotation_deg == 180);
  CHECK(q.placements[0].translation == P(1, 1));  // 180° about the origin: [−1,0]² moved to [0,1]²
}

TEST_CASE("boundary: strips are refused, kappa must be >= 0", "[nest][boundary]") {
  Layout L = sheet_instance(rect(0, 0, 3, 3), {{rect(0, 0, 1, 1), 1}});
  CHECK_THROWS_AS(nest::nest(L, boundary(-1)), Error);
  L.kind = LayoutKind::strip;
  L.strip_height = Rational(3);
  CHECK_THROWS_AS(nest::nest(L, boundary()), Error);
}
