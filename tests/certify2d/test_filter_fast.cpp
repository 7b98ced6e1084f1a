// The issue #12 goal B filters of certify (docs/filtered_kernel.md §11) against exact oracles:
//  * locate_off_boundary (winding rule on fk images) against packoracle::locate (exact rationals),
//    on points off the boundary, binary64-read, ulp- and 10^-30-nudged next to edges and vertex
//    lines, polygons with a hole; plus cases the filter must refuse (kUnknown);
//  * the rectangle-containment and used-length filters on fk boxes: items 10^-20 outside / inside
//    the strip and two items whose right ends differ by 10^-20 (the exact answers are hand-derived).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/certify2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/certify2d/filter.hpp"

using namespace packoracle;
using namespace packoracle::certify;

namespace {

Rational q(const char* s) { return parse_exact(s); }
Point2 P(long x, long y) { return {Rational(x), Rational(y)}; }

Polygon square_with_hole() {
  return make_polygon({P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {{P(1, 1), P(1, 3), P(3, 3), P(3, 1)}});
}
Polygon star() {  // non-convex, with horizontal and vertical edges through vertex lines
  return make_polygon({P(0, 0), P(2, 1), P(4, 0), P(3, 2), P(4, 4), P(2, 3), P(0, 4), P(1, 2)}, {});
}

Rational coord() {
  const Rational base(*rc::gen::inRange(-1, 6));
  const Rational tiny("1/1000000000000000000000000000000");
  switch (*rc::gen::inRange(0, 6)) {
    case 0: return base;
    case 1: return base + tiny;
    case 2: return base - tiny;
    case 3: {
      const double b = base.get_d();
      return Rational(*rc::gen::arbitrary<bool>() ? std::nextafter(b, 10.0) : std::nextafter(b, -10.0));
    }
    case 4: return Rational(*rc::gen::inRange(-10, 60) * 0.1);  // binary64 of k/10
    default: return base + Rational(1, 2);
  }
}

Layout strip_layout(const std::vector<Point2>& translations) {
  Layout L;
  L.format = "test";
  L.kind = LayoutKind::strip;
  ItemType t;
  t.id = "sq";
  t.shape = make_polygon({P(0, 0), P(1, 0), P(1, 1), P(0, 1)}, {});
  t.demand = static_cast<long>(translations.size());
  L.items.push_back(t);
  L.strip_width = Rational(10);
  L.strip_height = Rational(3);
  Container c;
  c.id = "strip";
  c.shape = make_polygon({P(0, 0), P(10, 0), P(10, 3), P(0, 3)}, {});
  c.is_rectangle = true;
  L.containers.push_back(c);
  for (const Point2& tr : translations) {
    Placement p;
    p.item = 0;
    p.translation = tr;
    L.placements.push_back(p);
  }
  return L;
}

}  // namespace

TEST_CASE("property: locate_off_boundary agrees with the exact locate whenever it answers", "[property]") {
  rc::prop("filtered locate", [] {
    const Polygon poly = *rc::gen::arbitrary<bool>() ? square_with_hole() : star();
    const Point2 p{coord(), coord()};
    const Location exact = locate(p, poly);
    RC_PRE(exact != Location::boundary);  // the filter's precondition
    const detail::FPoly f = detail::make_fpoly(poly);
    const int got = detail::locate_off_boundary(fk::approx(p), f);
    RC_TAG(got == fk::kUnknown ? "refused" : "decided");
    if (got != fk::kUnknown) RC_ASSERT(got == (exact == Location::inside ? 1 : 0));
  });
}

TEST_CASE("locate_off_boundary refuses what its images cannot tell", "[certify]") {
  const Polygon sq = make_polygon({P(0, 0), P(1, 0), P(1, 1), P(0, 1)}, {});
  const detail::FPoly f = detail::make_fpoly(sq);
  // 1 ± 10^-30 is cached as 1 ± 2^-52: the comparison with the edge's y = 1 cannot be certified
  CHECK(detail::locate_off_boundary(fk::approx(Point2{q("0.5"), q("1.000000000000000000000000000001")}), f) == fk::kUnknown);
  CHECK(detail::locate_off_boundary(fk::approx(Point2{q("0.5"), q("0.999999999999999999999999999999")}), f) == fk::kUnknown);
  CHECK(locate(Point2{q("0.5"), q("0.999999999999999999999999999999")}, sq) == Location::inside);
  // a dyadic 2^-40 away is exact in binary64: decided
  CHECK(detail::locate_off_boundary(fk::approx(Point2{q("0.5"), Rational(1) + Rational(1, 1099511627776)}), f) == 0);
  CHECK(detail::locate_off_boundary(fk::approx(Point2{q("0.5"), Rational(1) - Rational(1, 1099511627776)}), f) == 1);
  // in the hole is outside
  CHECK(detail::locate_off_boundary(fk::approx(P(2, 2) ), detail::make_fpoly(square_with_hole())) == 0);
}

TEST_CASE("fk::lower is a lower bound, strict for a non-dyadic value", "[certify]") {
  CHECK(Rational(fk::lower(Rational(1, 3))) < Rational(1, 3));
  CHECK(Rational(fk::upper(Rational(1, 3))) > Rational(1, 3));
  CHECK(fk::lower(Rational(10)) == 10.0);
  CHECK(Rational(fk::lower(q("-0.1"))) < q("-0.1"));
  CHECK(fk::lower(Rational(mpz_class(1) << 600)) == -INFINITY);  // out of range: unbounded
}

TEST_CASE("rectangle and used-length filters: 10^-20 outside, inside, and the exact used length", "[certify]") {
  const Rational tiny = q("0.00000000000000000001");
  {  // right end at 10 + 10^-20: the box filter refuses, the exact test reports it outside
    const Report r = certify::certify(strip_layout({{Rational(9) + tiny, Rational(0)}}), Options{});
    CHECK(r.verdict == Verdict::infeasible);
    CHECK(r.container_violations == 1);
  }
  {  // right end at 10 − 10^-20 and exactly 10: inside
    const Report r = certify::certify(strip_layout({{Rational(9) - tiny, Rational(0)}, {Rational(9), Rational(2)}}), Options{});
    CHECK(r.verdict == Verdict::feasible);
  }
  {  // used length = the larger right end, which differs from the other by 10^-20
    const Report r = certify::certify(strip_layout({{Rational(5), Rational(0)}, {Rational(5) + tiny, Rational(2)}, {Rational(0), Rational(0)}}), Options{});
    REQUIRE(r.metrics.strip);
    REQUIRE(r.metrics.strip->used_length);
    CHECK(*r.metrics.strip->used_length == Rational(6) + tiny);
  }
}
