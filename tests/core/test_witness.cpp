// Exact witnesses without an iteration cap (issue #14 item 7). Before, interior_point and
// nudge_inside_both halved a step at most 2000 times: on a needle of height h the step must drop
// below ~h, i.e. 2^-k < 2^-2400 needs k > 2400 halvings, so these shapes threw
// internal "no interior point found" / "crossing witness not found" (CLI exit 70).
// Oracles: hand-derived half-plane descriptions of the needles, not the predicates under test.
#include <catch2/catch.hpp>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/internal.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::P;

namespace {
Rational tiny_pow2(int k) {
  Rational r(1);
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), k);
  return r;
}
Rational tiny_pow10(int k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, k);
  Rational r(mpz_class(1), p);
  r.canonicalize();
  return r;
}
// strictly inside the needle (0,0), (L,0), (L,h): 0 < y, y·L < h·x, x < L
bool in_needle(const Point2& w, const Rational& L, const Rational& h) { return 0 < w.y && w.y * L < h * w.x && w.x < L; }
}  // namespace

// strictly inside the sliver parallelogram (0,0), (1,0), (2,h), (1,h)
bool in_sliver(const Point2& w, const Rational& h) { return 0 < w.y && w.y < h && w.y < h * w.x && h * (w.x - 1) < w.y; }

TEST_CASE("interior_point: slivers of height 2^-2400 and 10^-700", "[witness]") {
  // Every edge of the parallelogram is long, so the old nudge from an edge midpoint along its
  // normal needed > 2000 halvings: seen failing ("no interior point found") with the old loop.
  for (const Rational& h : {tiny_pow2(2400), tiny_pow10(700)}) {
    const Polygon sliver = make_polygon({P(0, 0), P(1, 0), Point2{Rational(2), h}, Point2{Rational(1), h}}, {});
    CHECK(in_sliver(interior_point(sliver), h));
    CHECK(in_sliver(detail::interior_point(sliver.outer), h));  // the Ring signature
    const Ring cw{Point2{Rational(1), h}, Point2{Rational(2), h}, P(1, 0), P(0, 0)};  // other orientation
    CHECK(in_sliver(detail::interior_point(cw), h));
    // a needle triangle, too
    const Polygon needle = make_polygon({P(0, 0), P(1, 0), Point2{Rational(1), h}}, {});
    CHECK(in_needle(interior_point(needle), Rational(1), h));
  }
}

TEST_CASE("interior_point: polygon with a hole, lowest slab", "[witness]") {
  const Polygon sq = make_polygon({P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {{P(1, 1), P(1, 3), P(3, 3), P(3, 1)}});
  const Point2 w = interior_point(sq);
  CHECK(((0 < w.x && w.x < 4 && 0 < w.y && w.y < 1) || (0 < w.x && w.x < 1 && 0 < w.y && w.y < 4)));
  // a hole 10^-700 above the outer bottom: the lowest slab is a sliver under the hole
  const Rational s = tiny_pow10(700);
  const Polygon u = make_polygon({P(0, 0), P(4, 0), P(4, 4), P(0, 4)},
                                 {{Point2{Rational(1), s}, P(1, 3), P(3, 3), Point2{Rational(3), s}}});
  const Point2 v = interior_point(u);
  CHECK((0 < v.x && v.x < 4 && 0 < v.y && v.y < s));
}

TEST_CASE("interiors_overlap: crossing witness inside a 2^-2400 needle", "[witness]") {
  const Rational h = tiny_pow2(2400);
  const Polygon a = make_polygon({P(0, 0), P(2, 0), Point2{Rational(2), h}}, {});  // needle, L = 2
  const Polygon b = make_polygon({P(1, -1), P(3, -1), P(3, 1), P(1, 1)}, {});
  const auto w = interiors_overlap(a, b);
  REQUIRE(w);
  CHECK(in_needle(*w, Rational(2), h));
  CHECK((1 < w->x && w->x < 3 && -1 < w->y && w->y < 1));
  CHECK_FALSE(touch(a, b));
  CHECK(intersects(a, b));
}

TEST_CASE("interiors_overlap: shared-edge witness between two 10^-700 slivers", "[witness]") {
  const Rational h = tiny_pow10(700), h2 = 2 * tiny_pow10(700);
  const Polygon a = make_polygon({P(0, 0), P(1, 0), Point2{Rational(1), h}}, {});
  const Polygon b = make_polygon({P(0, 0), P(1, 0), Point2{Rational(1), h2}}, {});
  const auto w = interiors_overlap(a, b);
  REQUIRE(w);
  CHECK(in_needle(*w, Rational(1), h));
  CHECK(in_needle(*w, Rational(1), h2));
  // mirrored: the slivers on opposite sides of the shared edge only touch
  const Polygon c = make_polygon({P(0, 0), Point2{Rational(1), -h}, P(1, 0)}, {});
  CHECK_FALSE(interiors_overlap(a, c));
  CHECK(touch(a, c));
}

TEST_CASE("interiors_overlap: vertex of a sliver strictly inside the other polygon", "[witness]") {
  // a's tip (3/2, h/2)-region lies inside b; no edge of a crosses b's boundary except near x = 1
  const Rational h = tiny_pow2(3000);
  const Polygon a = make_polygon({P(0, 0), P(2, 0), Point2{Rational(2), h}}, {});
  const Polygon b = make_polygon({P(1, -1), P(5, -1), P(5, 1), P(1, 1)}, {});
  const auto w = interiors_overlap(b, a);
  REQUIRE(w);
  CHECK(in_needle(*w, Rational(2), h));
}
