// The one filtered kernel (issue #14, docs/filtered_kernel.md): every filter answer equals the
// exact GMP sign, every box contains its exact point, on generators that reach the hard cases
// (ulp nudges of collinear points, binary64-read and decimal coordinates, 1e15 offsets, subnormal
// and sub-subnormal magnitudes, images whose conversion error saturates its bound), and the filter
// does answer on easy inputs. The oracle is plain GMP arithmetic written here.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/predicates.hpp"
#include "src/core/filtered_kernel.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;

namespace {

Rational pow2(int k) {
  Rational r(1);
  if (k >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), k);
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), -k);
  return r;
}
Rational pow10(int k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(k)));
  Rational r = k >= 0 ? Rational(p) : Rational(1) / Rational(p);
  r.canonicalize();
  return r;
}
int exact_orient(const Point2& a, const Point2& b, const Point2& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}
bool in_box(const fk::FBox& b, const Point2& p) {
  auto le = [](double lo, const Rational& v) { return std::isinf(lo) ? lo < 0 : Rational(lo) <= v; };
  auto ge = [](double hi, const Rational& v) { return std::isinf(hi) ? hi > 0 : v <= Rational(hi); };
  return le(b.x0, p.x) && ge(b.x1, p.x) && le(b.y0, p.y) && ge(b.y1, p.y);
}
double nudge(double v, int k) {
  for (; k > 0; --k) v = std::nextafter(v, INFINITY);
  for (; k < 0; ++k) v = std::nextafter(v, -INFINITY);
  return v;
}

// Coordinate frames: v ↦ offset + scale·v, exact. 0: binary64 as is; 1: 1e15 offset; 2: decimal
// (non-dyadic) scale; 3: subnormal range 1e-310; 4: below subnormal 2^-1100; 5: 10^-700; 6: huge 2^600.
Rational frame(int f, double v) {
  const Rational q(v);
  switch (f) {
    case 0: return q;
    case 1: return pow10(15) - 7 + q;
    case 2: return Rational(1, 3) + q * Rational(1, 7);
    case 3: return q * pow10(-310);
    case 4: return q * pow2(-1100);
    case 5: return q * pow10(-700);
    default: return q * pow2(600);
  }
}

// A double with a random 53-bit mantissa and exponent in [-40, 40], or a small integer.
rc::Gen<double> gen_double() {
  return rc::gen::exec([] {
    if (*rc::gen::inRange(0, 4) == 0) return static_cast<double>(*rc::gen::inRange(-20, 21));
    const double m = 1 + *rc::gen::inRange<long>(0, 1L << 52) * 0x1p-52;
    return std::ldexp(*rc::gen::arbitrary<bool>() ? m : -m, *rc::gen::inRange(-40, 41));
  });
}

// Nearly collinear triples in one frame: c on line(a, b) in doubles, nudged by a few ulps.
struct Triple {
  Point2 a, b, c;
};
rc::Gen<Triple> gen_near_collinear() {
  return rc::gen::exec([] {
    const int f = *rc::gen::inRange(0, 7);
    const double ax = *gen_double(), ay = *gen_double(), bx = *gen_double(), by = *gen_double();
    const double t = *rc::gen::inRange(-8, 9) / 4.0;
    const double cx = nudge(ax + t * (bx - ax), *rc::gen::inRange(-3, 4));
    const double cy = nudge(ay + t * (by - ay), *rc::gen::inRange(-3, 4));
    return Triple{{frame(f, ax), frame(f, ay)}, {frame(f, bx), frame(f, by)}, {frame(f, cx), frame(f, cy)}};
  });
}

// An exact value whose truncated image saturates its error bound: image ±2^e (a power of two, the
// only case where ulp(x̃) = 2^-52|x̃|) or a random double, value just short of the next double.
rc::Gen<Rational> gen_saturating() {
  return rc::gen::exec([] {
    const bool pow2_image = *rc::gen::arbitrary<bool>();
    double d = pow2_image ? std::ldexp(1.0, *rc::gen::inRange(-60, 60)) : *gen_double();
    if (d == 0) d = 1;
    if (*rc::gen::arbitrary<bool>()) d = -d;
    const Rational ulp(std::nextafter(std::fabs(d), INFINITY) - std::fabs(d));
    const Rational frac = 1 - pow2(-*rc::gen::inRange(1, 90));
    return Rational(Rational(d) + (d > 0 ? 1 : -1) * ulp * frac);  // truncates back to d
  });
}

}  // namespace

TEST_CASE("filtered kernel: images carry their stated bound", "[filtered_kernel]") {
  // dyadic 53-bit values are exact; decimals are not; tiny is 0 ± 2^-480; huge is NaN
  CHECK(fk::approx(Rational(3, 8)).e == 0);
  CHECK(fk::approx(Rational(1, 10)).e > 0);
  CHECK(fk::approx(pow10(-700)).x == 0);
  CHECK(fk::approx(pow10(-700)).e == 0x1p-480);
  CHECK(std::isnan(fk::approx(pow2(600)).x));
  CHECK(fk::approx(Rational(0)).e == 0);
  for (double t : {1.0, -1.0, 0.0, -0.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, -0x1p-1022, 4.0, -4.0, 1e300, -1e300, 0.1}) {
    CHECK(fk::detail::step_down(t) == std::nextafter(t, -INFINITY));
    CHECK(fk::detail::step_up(t) == std::nextafter(t, INFINITY));
  }
  const fk::FBox hb = fk::box(Point2{pow2(600), -pow2(600)});
  CHECK(in_box(hb, Point2{pow2(600), -pow2(600)}));
}

TEST_CASE("filtered kernel: translated probe boxes are rounded outward (nfp.cpp regression)", "[filtered_kernel]") {
  // Before issue #14, nfp.cpp boxed a translated vertex as [fl(x − ex), fl(x + ex)] with
  // x = fl(b̃ + p̃), ex = 2u|b̃| + 2u|p̃| + u|x| + 2e-300 and no outward rounding. For this vertex
  // that lower end is fl(−4 + 2^-50 − 3·2^-51) = −4 (a tie, rounded to even), above the exact
  // value −4 − 0.19·2^-51: the box missed its point (found by a brute-force search, 871 misses in
  // 2·10^6 saturating samples). The kernel's box contains it.
  const double bt = -4.0, pt = 0x1.cf8efbf109e08p-51;
  const Rational eps = pow2(-60);
  const Rational b = Rational(bt) - Rational(0x1p-50) * (1 - eps);  // truncates to −4
  const Rational p = Rational(pt) + Rational(std::nextafter(pt, 1.0) - pt) * (1 - eps);
  REQUIRE(b.get_d() == bt);
  REQUIRE(p.get_d() == pt);
  const Point2 exact{b + p, Rational(0)};
  const double x = bt + pt, ex = 2 * 0x1p-53 * 4 + 1e-300 + 2 * 0x1p-53 * std::fabs(pt) + 0x1p-53 * std::fabs(x) + 1e-300;
  CHECK(Rational(x - ex) > exact.x);  // the old box missed
  const fk::FPoint t = fk::translate(fk::approx(Point2{b, Rational(0)}), fk::approx(Point2{p, Rational(0)}));
  CHECK(in_box(fk::box(t), exact));
}

TEST_CASE("property: filtered orient == exact sign when it answers", "[property][filtered_kernel]") {
  rc::prop("orient", [] {
    const Triple t = *gen_near_collinear();
    const int s = fk::orient(fk::approx(t.a), fk::approx(t.b), fk::approx(t.c));
    const int e = exact_orient(t.a, t.b, t.c);
    RC_ASSERT(s == fk::kUnknown || s == e);
    RC_ASSERT(orientation(t.a, t.b, t.c) == e);
    RC_TAG(s == fk::kUnknown ? "unknown" : "answered");
    // on-segment: "certainly not" is never wrong
    if (fk::on_segment(fk::approx(t.c), fk::approx(t.a), fk::approx(t.b)) == 0)
      RC_ASSERT(!(e == 0 && std::min(t.a.x, t.b.x) <= t.c.x && t.c.x <= std::max(t.a.x, t.b.x) &&
                  std::min(t.a.y, t.b.y) <= t.c.y && t.c.y <= std::max(t.a.y, t.b.y)));
  });
}

TEST_CASE("property: filtered cross / dot / cmp == exact signs when they answer", "[property][filtered_kernel]") {
  rc::prop("cross dot cmp", [] {
    const Triple t = *gen_near_collinear();
    const Point2 u{t.b.x - t.a.x, t.b.y - t.a.y}, v{t.c.x - t.a.x, t.c.y - t.a.y};
    const fk::FPoint fu = fk::approx_diff(t.a, t.b), fv = fk::approx_diff(t.a, t.c);
    const int c = fk::cross(fu, fv), d = fk::dot(fu, fv);
    RC_ASSERT(c == fk::kUnknown || c == sgn(u.x * v.y - u.y * v.x));
    RC_ASSERT(d == fk::kUnknown || d == sgn(u.x * v.x + u.y * v.y));
    const fk::FPoint fa = fk::approx(t.a), fc = fk::approx(t.c);
    const int cx = fk::cmp_x(fa, fc), cy = fk::cmp_y(fa, fc);
    RC_ASSERT(cx == fk::kUnknown || cx == sgn(t.a.x - t.c.x));
    RC_ASSERT(cy == fk::kUnknown || cy == sgn(t.a.y - t.c.y));
  });
}

TEST_CASE("property: kernel boxes contain their exact points (saturated conversion errors)", "[property][filtered_kernel]") {
  rc::prop("boxes", [] {
    const Point2 b{*gen_saturating(), *gen_saturating()}, p{*gen_saturating(), *gen_saturating()};
    RC_ASSERT(in_box(fk::box(b), b));
    const fk::FPoint fb = fk::approx(b), fp = fk::approx(p);
    RC_ASSERT(in_box(fk::box(fk::translate(fb, fp)), Point2{b.x + p.x, b.y + p.y}));
    RC_ASSERT(in_box(fk::box(fk::midpoint(fb, fp)), Point2{(b.x + p.x) / 2, (b.y + p.y) / 2}));
    // the translated image also feeds orient (nfp.cpp probes): still sound
    const Point2 q{b.x + p.x, b.y + p.y};
    const Point2 a{*gen_saturating(), *gen_saturating()}, c{*gen_saturating(), *gen_saturating()};
    const int s = fk::orient(fk::approx(a), fk::translate(fb, fp), fk::approx(c));
    RC_ASSERT(s == fk::kUnknown || s == exact_orient(a, q, c));
  });
}

TEST_CASE("filtered kernel answers on easy inputs (it is not a filter that never answers)", "[filtered_kernel]") {
  // random decimal points in [-1000, 1000]^2 (frames 0, 1: also at a 1e15 offset, where
  // coordinates keep ~5 significant bits after the offset, so fewer answers are expected)
  for (int f : {0, 1, 2}) {
    unsigned long seed = 12345;
    auto next = [&] {
      seed = seed * 6364136223846793005UL + 1442695040888963407UL;
      return static_cast<long>((seed >> 33) % 2000001) - 1000000;
    };
    int answered = 0, n = 2000;
    for (int i = 0; i < n; ++i) {
      Point2 pts[3];
      for (Point2& q : pts) {
        q = {Rational(next(), 1000), Rational(next(), 1000)};
        q.x.canonicalize();
        q.y.canonicalize();
        if (f == 1) q = {q.x + pow10(15) - 7, q.y};
        if (f == 2) q = {q.x / 3, q.y / 7};
      }
      const int s = fk::orient(fk::approx(pts[0]), fk::approx(pts[1]), fk::approx(pts[2]));
      if (s != fk::kUnknown) {
        ++answered;
        REQUIRE(s == exact_orient(pts[0], pts[1], pts[2]));
      }
    }
    INFO("frame " << f << ": " << answered << " of " << n);
    CHECK(answered >= (f == 1 ? n / 2 : n * 95 / 100));
  }
}

// Issue #14 (certify.cpp grow()): broad-phase boxes grown by a radius r or a spacing σ were
// [x0 − g, x1 + g] rounded to nearest, which can land inside the exact box ± r (and g came from
// r.get_d()·(1 + 1e-12) + 1e-300, an epsilon). fk::grow rounds outward, fk::upper(r) ≥ r.
TEST_CASE("filtered kernel: grown boxes contain the exact box ± the exact amount", "[filtered_kernel]") {
  // the old formula: fl(1e16 − 0.9) = 1e16 (ulp 2 there), above the exact 1e16 − 9/10
  const double x = 1e16;
  const Rational r = test::Q("0.9");
  CHECK(Rational(x - r.get_d()) > Rational(x) - r);
  for (const Rational& v : std::vector<Rational>{Rational(x), Rational(1, 3), pow2(-1074), Rational(-pow10(-300)), pow10(300), Rational(-pow2(470))})
    for (const Rational& g : std::vector<Rational>{r, Rational(1, 3), pow2(-1074), pow10(-700), pow2(-53), pow10(400), Rational(0)}) {
      const fk::FBox b = fk::grow(fk::box(Point2{v, v}), fk::upper(g));
      CHECK(in_box(b, Point2{v - g, v - g}));
      CHECK(in_box(b, Point2{v + g, v + g}));
    }
  CHECK(fk::upper(Rational(0)) == 0);
  CHECK(std::isinf(fk::upper(pow10(400))));
  CHECK(fk::upper(pow10(-700)) > 0);
  CHECK(Rational(fk::upper(Rational(1, 3))) >= Rational(1, 3));
  const fk::FBox same = fk::box(Point2{Rational(1, 3), Rational(2)});
  CHECK(fk::grow(same, 0).x0 == same.x0);  // exact items: no growth
}

// ---- issue #12: image arithmetic and orient3 (docs/filtered_kernel.md §8) ------------------------
namespace {
struct P3 {
  Rational x, y, z;
};
int exact_orient3(const P3& a, const P3& b, const P3& c, const P3& d) {
  const Rational ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z,
                 wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  return sgn(ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx));
}
fk::FVec3 img(const P3& p) { return {fk::approx(p.x), fk::approx(p.y), fk::approx(p.z)}; }
// d nearly in the plane of a, b, c (in doubles), nudged by a few ulps, in one frame.
struct Quad {
  P3 a, b, c, d;
};
rc::Gen<Quad> gen_near_coplanar() {
  return rc::gen::exec([] {
    const int f = *rc::gen::inRange(0, 7);
    double v[9];
    for (double& x : v) x = *gen_double();
    const double s = *rc::gen::inRange(-8, 9) / 4.0, t = *rc::gen::inRange(-8, 9) / 4.0;
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = nudge(v[k] + s * (v[3 + k] - v[k]) + t * (v[6 + k] - v[k]), *rc::gen::inRange(-3, 4));
    auto p = [&](const double* q) { return P3{frame(f, q[0]), frame(f, q[1]), frame(f, q[2])}; };
    return Quad{p(v), p(v + 3), p(v + 6), p(d)};
  });
}
bool within(const fk::FNum& f, const Rational& v) {  // |v − x| ≤ e, exactly
  return std::isfinite(f.x) && std::isfinite(f.e) && abs(v - Rational(f.x)) <= Rational(f.e);
}
}  // namespace

TEST_CASE("property: filtered orient3 == exact sign when it answers", "[property][filtered_kernel]") {
  rc::prop("orient3 near-coplanar", [] {
    const Quad q = *gen_near_coplanar();
    const int s = fk::orient3(img(q.a), img(q.b), img(q.c), img(q.d));
    RC_ASSERT(s == fk::kUnknown || s == exact_orient3(q.a, q.b, q.c, q.d));
  });
  rc::prop("add / sub / mul images carry their bound (saturated inputs)", [] {
    const Rational a = *gen_saturating(), b = *gen_saturating();
    const fk::FNum fa = fk::approx(a), fb = fk::approx(b);
    RC_ASSERT(within(fk::add(fa, fb), a + b));
    RC_ASSERT(within(fk::sub(fa, fb), a - b));
    RC_ASSERT(within(fk::mul(fa, fb), a * b));
    RC_ASSERT(within(fk::mul(fk::sub(fa, fb), fk::add(fa, fb)), (a - b) * (a + b)));
  });
}

TEST_CASE("filtered orient3 answers on easy inputs; never on coplanar ones", "[filtered_kernel]") {
  std::uint64_t seed = 12;
  auto next = [&] { return seed = seed * 6364136223846793005ULL + 1442695040888963407ULL, (seed >> 33) % 2001; };
  int answered = 0, n = 2000;
  for (int i = 0; i < n; ++i) {
    P3 p[4];
    for (P3& q : p) q = {Rational(long(next()) - 1000, 1000), Rational(long(next()) - 1000, 1000) + 1000000, Rational(long(next()) - 1000, 1000)};
    const int s = fk::orient3(img(p[0]), img(p[1]), img(p[2]), img(p[3]));
    if (s == fk::kUnknown) continue;
    ++answered;
    REQUIRE(s == exact_orient3(p[0], p[1], p[2], p[3]));
  }
  CHECK(answered >= n * 95 / 100);
  const P3 a{Rational(1, 10), 0, 0}, b{0, Rational(1, 10), 0}, c{0, 0, Rational(1, 10)}, d{Rational(1, 30), Rational(1, 30), Rational(1, 30)};
  REQUIRE(exact_orient3(a, b, c, d) == 0);
  CHECK(fk::orient3(img(a), img(b), img(c), img(d)) == fk::kUnknown);
}
