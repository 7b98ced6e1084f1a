// The rotation enclosure radius (issue #14 item 1; docs/certify2d.md §3) against an independent
// oracle: the true rotated vertex R_θ v + t computed with MPFR at 4·bits + 64 bits of precision.
// PlacedShape::radius must bound the distance from every vertex of the midpoint polygon to the
// true vertex. The former bound (3/2)(h_c|x| + h_s|y|) fails this (first test case).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>
#include <mpfr.h>

#include <cmath>
#include <cstring>

#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;
using packoracle::test::Q;

namespace {

struct Mp {
  mpfr_t v;
  explicit Mp(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~Mp() { mpfr_clear(v); }
};

// |R_θ v + t − q| with R_θ at `prec` bits (round to nearest), returned as a double upper bound
// of the true distance (the rounding error, ~2^-prec·(|v| + |t|), is added).
double true_shift(const Rational& deg, const Point2& v, const Point2& t, const Point2& q, mpfr_prec_t prec) {
  Mp pi(prec), x(prec), c(prec), s(prec), a(prec), b(prec), dx(prec), dy(prec), tmp(prec);
  mpfr_const_pi(pi.v, MPFR_RNDN);
  const Rational ratio = deg / 180;
  mpfr_mul_q(x.v, pi.v, ratio.get_mpq_t(), MPFR_RNDN);
  mpfr_cos(c.v, x.v, MPFR_RNDN);
  mpfr_sin(s.v, x.v, MPFR_RNDN);
  auto coord = [&](mpfr_t out, const mpfr_t m1, const Rational& u, const mpfr_t m2, const Rational& w, int sign,
                   const Rational& tt, const Rational& qq) {
    mpfr_mul_q(a.v, m1, u.get_mpq_t(), MPFR_RNDN);
    mpfr_mul_q(b.v, m2, w.get_mpq_t(), MPFR_RNDN);
    if (sign < 0) mpfr_sub(out, a.v, b.v, MPFR_RNDN);
    else mpfr_add(out, a.v, b.v, MPFR_RNDN);
    const Rational d = tt - qq;
    mpfr_set_q(tmp.v, d.get_mpq_t(), MPFR_RNDN);
    mpfr_add(out, out, tmp.v, MPFR_RNDN);
  };
  coord(dx.v, c.v, v.x, s.v, v.y, -1, t.x, q.x);  // cos·x − sin·y + t_x − q_x
  coord(dy.v, s.v, v.x, c.v, v.y, +1, t.y, q.y);  // sin·x + cos·y + t_y − q_y
  mpfr_hypot(tmp.v, dx.v, dy.v, MPFR_RNDU);
  const double slack = std::ldexp(std::fabs(v.x.get_d()) + std::fabs(v.y.get_d()) + std::fabs(t.x.get_d()) + std::fabs(t.y.get_d()) + 1, -static_cast<int>(prec) + 8);
  return mpfr_get_d(tmp.v, MPFR_RNDU) + slack;
}

// radius ≥ true shift at every vertex (compared in doubles with the shift rounded up: the
// radius is ~2^-bits·|v| while the oracle error is ~2^-4bits·|v|).
void check_radius(const Polygon& shape, const Rational& deg, const Point2& t, int bits) {
  const PlacedShape ps = place(shape, deg, t, bits);
  RC_ASSERT(!ps.exact);
  RC_ASSERT(ps.polygon.outer.size() == shape.outer.size());
  const double r = std::nextafter(ps.radius.get_d(), HUGE_VAL);  // get_d truncates: one step up is >= the radius
  for (size_t k = 0; k < shape.outer.size(); ++k) {
    const double shift = true_shift(deg, shape.outer[k], t, ps.polygon.outer[k], 4 * bits + 64);
    RC_ASSERT(shift <= r);
  }
}

// A coordinate that reaches hard cases: 0, small and huge integers, binary64-read decimals.
Rational coordinate() {
  switch (*rc::gen::inRange(0, 5)) {
    case 0: return Rational(0);
    case 1: return Rational(*rc::gen::inRange(-1000, 1001));
    case 2: return Rational(static_cast<long>(*rc::gen::inRange(-1000000, 1000001))) * Rational(1000000000L);  // up to 1e15
    case 3: {
      const double d = *rc::gen::inRange(-1000000, 1000001) / 997.0;  // a binary64 value, exactly
      return Rational(d);
    }
    default: return Rational(*rc::gen::inRange(1, 1000000), *rc::gen::inRange(1, 1000000));
  }
}

Rational angle() {
  switch (*rc::gen::inRange(0, 4)) {
    case 0: {
      int d = *rc::gen::inRange(-719, 720);
      if (d % 90 == 0) d += 1;
      return Rational(d);
    }
    case 1: {  // just off a quarter turn: 90k ± 10^-m
      Rational eps(1);
      for (int m = *rc::gen::inRange(1, 30); m > 0; --m) eps /= 10;
      return Rational(90 * *rc::gen::inRange(-4, 5)) + (*rc::gen::inRange(0, 2) ? eps : Rational(-eps));
    }
    case 2: return Rational(*rc::gen::inRange(-100000, 100000), *rc::gen::inRange(1, 997)) + Rational(1, 1009);
    default: return Rational(*rc::gen::inRange(-36000, 36000) / 100.0 + 1.0 / 3);  // binary64-read angle
  }
}

}  // namespace

TEST_CASE("rotation radius: the former bound misses the shift of (0, 1000) at 0.5 degrees", "[certify][rotation]") {
  // Independent of place(): the enclosure half-widths, the midpoint (c, s), and the true shift
  // |(R − M)(0, 1000)| from the 4·256+64-bit oracle.
  const int bits = 256;
  const TrigEnclosure e = trig_enclosure(Q("0.5"), bits);
  const Rational hc = (e.cos_hi - e.cos_lo) / 2, hs = (e.sin_hi - e.sin_lo) / 2;
  const Rational c = (e.cos_lo + e.cos_hi) / 2, s = (e.sin_lo + e.sin_hi) / 2;
  const Point2 p{Rational(0), Rational(1000)}, o{Rational(0), Rational(0)};
  const Point2 mid{c * p.x - s * p.y, s * p.x + c * p.y};
  const double shift = true_shift(Q("0.5"), p, o, mid, 4 * bits + 64);
  const Rational old_bound_q = Rational(3, 2) * (hc * abs(p.x) + hs * abs(p.y));
  const double old_bound = old_bound_q.get_d();
  INFO("shift " << shift << ", former bound " << old_bound);
  CHECK(shift > 2 * old_bound);  // the issue: about 5x
  // the corrected radius covers it
  const Polygon tri = make_polygon({p, {Rational(1), Rational(1000)}, {Rational(0), Rational(999)}}, {});
  const PlacedShape ps = place(tri, Q("0.5"), o, bits);
  CHECK(ps.radius.get_d() >= shift);
  CHECK(ps.radius == (hc + hs) * 1001);  // max over the vertices of (h_c + h_s)(|x| + |y|)
}

TEST_CASE("rotation radius bounds the true displacement (MPFR at 4x the bits)", "[property][rotation]") {
  rc::prop("radius >= |R v + t - M v - t| at every vertex", [] {
    static const int kBits[] = {64, 65, 80, 128, 256, 512};
    const int bits = kBits[*rc::gen::inRange(0, 6)];
    const Rational deg = angle();
    const Rational quarters = reduce_degrees(deg) / 90;
    if (quarters.get_den() == 1) return;  // quarter turn: exact
    const Point2 v{coordinate(), coordinate()};
    const Point2 t{coordinate(), coordinate()};
    static const char* kSizes[] = {"1", "1/10000000000", "100000"};
    const Rational u = Q(kSizes[*rc::gen::inRange(0, 3)]);
    const Polygon tri = make_polygon({v, {v.x + u, v.y}, {v.x, v.y + u}}, {});
    check_radius(tri, deg, t, bits);
  });
}
