// Boundary mode of the exact nester (§1.6; issue #8; docs/nest.md §9): hand-derived rim-contact
// scores and placements, and the exact comparison of sums of square roots.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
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

nest::Options boundary(const Rational& kappa = ratio(1, 4), std::optional<Rational> tolerance = std::nullopt) {
  nest::Options o;
  o.mode = nest::Mode::boundary;
  o.kappa = kappa;
  o.tolerance = tolerance;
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

// ---- --tolerance τ (docs/nest.md §9): an edge with both ends within τ of a rim edge's line ----

namespace {

// A 8×2 part with a roof (apex (4,0)) and, on top, feet [0,1] and [7,8] at y = 2 with a recess
// [1,7] at y = 19/10: its long top edge runs 1/10 below any rim it is pushed against.
Polygon recessed_bar() {
  return make_polygon({P(4, 0), P(8, 1), P(8, 2), P(7, 2), P("7", "19/10"), P("1", "19/10"), P(1, 2), P(0, 2), P(0, 1)}, {});
}

SqrtSum contact_at(const Polygon& sheet, const Polygon& part, const Rational& tau) {
  const nest::detail::Rim rim = nest::detail::make_rim(sheet, tau);
  return nest::detail::boundary_score(rim, {}, nest::detail::rim_contact(rim, part)).contact;
}

}  // namespace

TEST_CASE("boundary tolerance: a recess 1/10 from the rim counts at tau = 1/10, not at 1/20", "[nest][boundary]") {
  // Sheet [0,10]², P = 40; F = [0,2]×[0,8]. By hand, at (0,8): top feet 1 + 1, left side 1 = 3;
  // with τ ≥ 1/10 the recess (1,9.9)–(7,9.9) joins: top [0,8] = 8, c = 9. (2,8) the same; (0,0)
  // and (2,0): a side 1 (the apex is a point). per(B) = 51/5 + 2√17 ≈ 18.45, κ = 1/4: threshold
  // ≈ 4.61. τ = 1/10: (0,8) wins (tie with (2,8) by least x), 9 ≥ 4.61, placed by boundary.
  // τ = 1/20 (and 0): the best is 3 < 4.61, so the part falls back to bottom-left (0,0).
  const Polygon sheet = rect(0, 0, 10, 10), bar = recessed_bar();
  CHECK((contact_at(sheet, translated(bar, P(0, 8)), ratio(1, 10)) - S({{9, 1}})).sign() == 0);
  CHECK((contact_at(sheet, translated(bar, P(0, 8)), ratio(1, 20)) - S({{3, 1}})).sign() == 0);
  CHECK((contact_at(sheet, translated(bar, P(0, 8)), Rational(0)) - S({{3, 1}})).sign() == 0);
  CHECK((contact_at(sheet, translated(bar, P(0, 8)), ratio(99, 1000)) - S({{3, 1}})).sign() == 0);  // just short
  CHECK((contact_at(sheet, translated(bar, P(2, 8)), ratio(1, 10)) - S({{9, 1}})).sign() == 0);
  CHECK((contact_at(sheet, bar, ratio(1, 10)) - S({{1, 1}})).sign() == 0);
  const Layout L = sheet_instance(sheet, {{bar, 1}});
  const nest::NestResult t10 = nest::nest(L, boundary(ratio(1, 4), ratio(1, 10)));
  REQUIRE(t10.placements.size() == 1u);
  CHECK(t10.placements[0].translation == P(0, 8));
  CHECK(t10.placements[0].by_boundary);
  CHECK(t10.stats.boundary_placements == 1);
  CHECK(t10.report.verdict == certify::Verdict::feasible);
  for (const std::optional<Rational>& tau : {std::optional<Rational>(ratio(1, 20)), std::optional<Rational>()}) {
    const nest::NestResult t = nest::nest(L, boundary(ratio(1, 4), tau));
    REQUIRE(t.placements.size() == 1u);
    CHECK(t.placements[0].translation == P(0, 0));
    CHECK_FALSE(t.placements[0].by_boundary);
    CHECK(t.stats.boundary_fallbacks == 1);
  }
}

TEST_CASE("boundary tolerance: a slanted rim edge of length sqrt 40", "[nest][boundary]") {
  // Rim: the triangle (0,0),(6,2),(0,6); e = (0,0)→(6,2), |e|² = 40, τ²|e|² = 2/5 for τ = 1/10.
  // A point (3,1)·s + t·(−1,3) has cross(e, q) = 20t: within τ iff t² ≤ 1/1000.
  const Polygon tri = make_polygon({P(0, 0), P(6, 2), P(0, 6)}, {});
  const Rational tau = ratio(1, 10);
  // (1) an edge parallel to e at t = 1/40, from u = (59/40, 23/40) (u = 1/4 on e) to
  // v = (179/40, 63/40) (3/4): c = (1/2)·√40 = √10; the other edges are far from every rim line.
  const Point2 in{ratio(-1, 2), ratio(3, 2)};
  const Point2 u = P("59/40", "23/40"), v = P("179/40", "63/40");
  const Polygon quad = make_polygon({u, v, {v.x + in.x, v.y + in.y}, {u.x + in.x, u.y + in.y}}, {});
  CHECK((contact_at(tri, quad, tau) - S({{1, 10}})).sign() == 0);  // (1/2)·√40 against √10: CORE decides 0
  CHECK(contact_at(tri, quad, Rational(0)).sign() == 0);
  // the same edge at t = 1/30: cross² = 4/9 > 2/5, not in contact
  const Point2 sh{ratio(-1, 120), ratio(3, 120)};  // (1/30 − 1/40)·(−1,3)
  CHECK(contact_at(tri, translated(quad, sh), tau).sign() == 0);
  // (2) a slanted edge from (3,1) on e (u = 1/2) to v (t = 1/40, u = 3/4): c = (1/4)·√40 = (1/2)√10;
  // at τ = 0 it only touches e at a point
  const Polygon wedge = make_polygon({P(3, 1), v, P(3, 2)}, {});
  SqrtSum half10;
  half10.add(ratio(1, 2), 10);
  CHECK((contact_at(tri, wedge, tau) - half10).sign() == 0);
  CHECK(contact_at(tri, wedge, Rational(0)).sign() == 0);
}

TEST_CASE("boundary tolerance: the overlap term |A(p) ∩ O| can be non-zero", "[nest][boundary]") {
  // Rim [0,10]², τ = 1/10. A1 = [0,4]×[0,1/20]: bottom [0,4] (its top edge at 1/20 too) and the
  // left side 1/20: c = 81/20. A2 = [2,6]×[1/20,1] sits on A1 (touching, interior-disjoint): its
  // bottom edge is 1/20 from the rim, c = 4, O ∩ = [2,4] = 2, score 4 − 2·2 = 0.
  const nest::detail::Rim rim = nest::detail::make_rim(rect(0, 0, 10, 10), ratio(1, 10));
  const Polygon a1 = make_polygon({P(0, 0), P(4, 0), P("4", "1/20"), P("0", "1/20")}, {});
  const Polygon a2 = make_polygon({P("2", "1/20"), P("6", "1/20"), P(6, 1), P(2, 1)}, {});
  nest::detail::Occupancy occ;
  const auto c1 = nest::detail::rim_contact(rim, a1);
  CHECK((nest::detail::boundary_score(rim, occ, c1).contact - S({{81, ratio(1, 400)}})).sign() == 0);  // 81/20 = 81·√(1/400)
  nest::detail::occupy(occ, c1);
  const auto s2 = nest::detail::boundary_score(rim, occ, nest::detail::rim_contact(rim, a2));
  CHECK((s2.contact - S({{4, 1}})).sign() == 0);
  CHECK(s2.score.sign() == 0);
  CHECK(nest::detail::rim_contact(nest::detail::make_rim(rect(0, 0, 10, 10)), a2)[0].empty());  // τ = 0: no contact
}

TEST_CASE("boundary tolerance: tau < 0 and tau outside boundary mode are refused", "[nest][boundary]") {
  const Layout L = sheet_instance(rect(0, 0, 3, 3), {{rect(0, 0, 1, 1), 1}});
  CHECK_THROWS_AS(nest::nest(L, boundary(ratio(1, 4), Rational(-1, 10))), Error);
  nest::Options bl;
  bl.tolerance = Rational(0);
  CHECK_THROWS_AS(nest::nest(L, bl), Error);
  CHECK_NOTHROW(nest::nest(L, boundary(ratio(1, 4), Rational(0))));
}

namespace {

// Contact on an axis-rectangle rim by a second method: per rim side (a line x = c or y = c), the part
// edges with both ends at coordinate distance ≤ τ, their intervals along the side clipped to it and
// merged. Coordinates only: no cross or dot product. Lengths per rim edge, rational.
std::vector<Rational> axis_contact_tau(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1,
                                       const Ring& part, const Rational& tau) {
  // rect() order: (x0,y0) (x1,y0) (x1,y1) (x0,y1): bottom, right, top, left
  struct Side { bool horizontal; Rational c, lo, hi; };
  const Side sides[4] = {{true, y0, x0, x1}, {false, x1, y0, y1}, {true, y1, x0, x1}, {false, x0, y0, y1}};
  std::vector<Rational> out;
  for (const Side& s : sides) {
    std::vector<std::pair<Rational, Rational>> iv;
    for (size_t i = 0; i < part.size(); ++i) {
      const Point2& u = part[i];
      const Point2& v = part[(i + 1) % part.size()];
      const Rational du = s.horizontal ? u.y - s.c : u.x - s.c, dv = s.horizontal ? v.y - s.c : v.x - s.c;
      if (abs(du) > tau || abs(dv) > tau) continue;
      Rational a = s.horizontal ? u.x : u.y, b = s.horizontal ? v.x : v.y;
      if (b < a) std::swap(a, b);
      a = std::max(a, s.lo), b = std::min(b, s.hi);
      if (a < b) iv.emplace_back(a, b);
    }
    std::sort(iv.begin(), iv.end());
    Rational len = 0, end = s.lo;
    for (const auto& [a, b] : iv) {
      const Rational from = std::max(a, end);
      if (b > from) len += b - from, end = b;
    }
    out.push_back(len);
  }
  return out;
}

// An exact rotation by (3/5, 4/5): lengths and distances are kept, so the oracle still holds.
Point2 turn(const Point2& p) { return {(3 * p.x - 4 * p.y) / 5, (4 * p.x + 3 * p.y) / 5}; }

}  // namespace

TEST_CASE("boundary tolerance properties: contact matches a coordinate oracle, is monotone in tau, tau = 0 is exact contact",
          "[property][nest][boundary]") {
  rc::prop("tolerance", [] {
    // the rim: an axis rectangle, sometimes far from the origin or at a binary64 scale
    const Rational s = *rc::gen::element(Rational(1), ratio(3, 1024), Rational(0.1));
    const Rational off = *rc::gen::element(Rational(0), Rational(1000000000) + ratio(1, 3));
    const int W = *rc::gen::inRange(1, 6), H = *rc::gen::inRange(1, 6);
    const Rational x0 = off, y0 = -off, x1 = off + W * s, y1 = -off + H * s;
    // τ: 0, 1/10 of the scale, a binary64 value, or a small rational
    const std::vector<Rational> taus = {0, s / 10, s * Rational(0.05), s * ratio(*rc::gen::inRange(1, 40), 37)};
    // part vertices: near a rim side (offsets 0, ±τ exactly, ±ulp-like nudges, random), or anywhere
    const bool one_side = *rc::gen::inRange(0, 3) == 0;
    const int side0 = *rc::gen::inRange(0, 4);
    const int n = *rc::gen::inRange(3, 7);
    Ring part;
    for (int i = 0; i < n; ++i) {
      const int side = one_side ? side0 : *rc::gen::inRange(0, 5);
      const Rational along = ratio(*rc::gen::inRange(-4, 8 * std::max(W, H) + 4), 8) * s;
      Rational d = *rc::gen::element(Rational(0), taus[1], -taus[1], taus[2], taus[3], s * ratio(1, 1 << 20),
                                     s * ratio(*rc::gen::inRange(-30, 31), 100));
      if (one_side && *rc::gen::inRange(0, 2) == 0) d = -abs(d);  // d < 0: outside the rim box
      switch (side) {
        case 0: part.push_back({x0 + along, y0 + d}); break;
        case 1: part.push_back({x1 - d, y0 + along}); break;
        case 2: part.push_back({x0 + along, y1 - d}); break;
        case 3: part.push_back({x0 + d, y0 + along}); break;
        default: part.push_back({x0 + along, y0 + ratio(*rc::gen::inRange(0, 8 * H + 1), 8) * s});
      }
    }
    const bool turned = *rc::gen::inRange(0, 2) == 0;  // a slanted rim: everything rotated exactly
    Polygon rim_poly = rect(0, 0, 1, 1);
    rim_poly.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    Polygon placed;
    placed.outer = part;
    if (turned) {
      for (Point2& p : rim_poly.outer) p = turn(p);
      for (Point2& p : placed.outer) p = turn(p);
    }
    const Rational len[4] = {W * s, H * s, W * s, H * s};
    std::vector<nest::detail::Intervals> prev;
    Rational any = 0;
    std::vector<Rational> sorted = taus;
    std::sort(sorted.begin(), sorted.end());
    for (const Rational& tau : sorted) {
      const nest::detail::Rim rim = nest::detail::make_rim(rim_poly, tau);
      RC_ASSERT(rim.edges.size() == 4u);
      const auto c = nest::detail::rim_contact(rim, placed);
      const std::vector<Rational> oracle = axis_contact_tau(x0, y0, x1, y1, part, tau);
      for (size_t e = 0; e < 4; ++e) {
        RC_ASSERT(nest::detail::measure(c[e]) * len[e] == oracle[e]);
        if (!prev.empty()) RC_ASSERT(nest::detail::measure_of_intersection(prev[e], c[e]) == nest::detail::measure(prev[e]));
        any += oracle[e];
      }
      prev = c;
    }
    RC_TAG(any > 0 ? "some contact" : "no contact");
    RC_TAG(turned ? "slanted rim" : "axis rim");
  });
}
