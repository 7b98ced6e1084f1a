// The filtered exact kernel (issue #14; derivation and constants: docs/filtered_kernel.md).
#include "src/core/filtered_kernel.hpp"

#include <limits>

namespace packoracle::fk {

namespace {
constexpr double kU = 0x1p-53;            // unit roundoff of binary64, round to nearest
constexpr double kTiny = 0x1p-480;        // |v| below this is cached as 0 ± kTiny (§2)
constexpr double kGrow = 1 + 0x1p-40;     // covers the rounding of the bound itself (§4, ≤ 24 ops)
constexpr double kEta = 0x1p-1000;        // covers every underflow (≤ 64 ops × 2^-1075) (§4)
constexpr double kMax = 0x1p490;          // translate / midpoint results beyond this become NaN (§5)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// sign of D1·D2 − D3·D4 (minus) or D1·D2 + D3·D4, where |Di − di| ≤ ei (§3–4).
inline int sign_of(double d1, double e1, double d2, double e2, double d3, double e3, double d4, double e4,
                   bool minus) {
  const double p1 = d1 * d2, p2 = d3 * d4, r = minus ? p1 - p2 : p1 + p2;
  const double b = (std::fabs(d1) * e2 + std::fabs(d2) * e1 + e1 * e2 + std::fabs(d3) * e4 + std::fabs(d4) * e3 +
                    e3 * e4 + kU * (std::fabs(p1) + std::fabs(p2) + std::fabs(r))) * kGrow + kEta;
  if (r > b) return 1;   // false when r or b is NaN
  if (r < -b) return -1;
  return kUnknown;
}
// image of the difference of two images: value, bound (§3: input errors plus one rounding)
inline double diff(double b, double a, double eb, double ea, double& e) {
  const double d = b - a;
  e = (ea + eb + kU * std::fabs(d)) * kGrow + 0x1p-1074;  // + one underflow of kU·|d| (§4)
  return d;
}
inline FNum bounded(double x, double e) {
  if (!(std::fabs(x) <= kMax)) return {kNaN, kNaN};
  return {x, e};
}
inline double lo(double x, double e) {
  if (std::isnan(x)) return -kInf;
  return e == 0 ? x : std::nextafter(x - e, -kInf);
}
inline double hi(double x, double e) {
  if (std::isnan(x)) return kInf;
  return e == 0 ? x : std::nextafter(x + e, kInf);
}
}  // namespace

FNum approx(const Rational& v) {
  const double d = v.get_d();  // truncates toward zero
  const double a = std::fabs(d);
  const bool dyadic = mpz_popcount(v.get_den_mpz_t()) == 1;  // denominator 2^j (1 included)
  if (a >= 0x1p-480 && a < 0x1p478) {
    // normal range: |v − d| < ulp(d) ≤ 2^-52 |d|; exact when v is a 53-bit dyadic
    if (dyadic && mpz_sizeinbase(v.get_num_mpz_t(), 2) <= 53) return {d, 0};
    return {d, 0x1p-52 * a};
  }
  if (sgn(v) == 0) return {0, 0};
  // outside the fast range: decide by the exact binary exponent, 2^(k−1) < |v| < 2^(k+1)
  const long k = static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 2));
  if (k + 1 <= -480) return {0, kTiny};
  if (k + 1 > 479) return {kNaN, kNaN};
  if (dyadic && mpz_sizeinbase(v.get_num_mpz_t(), 2) <= 53) return {d, 0};
  return {d, 0x1p-52 * a};  // here 2^-481 < |v| < 2^479, so d is normal
}

FPoint approx(const Point2& p) {
  const FNum x = approx(p.x), y = approx(p.y);
  return {x.x, y.x, x.e, y.e};
}

FPoint approx_diff(const Point2& a, const Point2& b) {
  return approx(Point2{b.x - a.x, b.y - a.y});
}

FPoint translate(const FPoint& p, const FPoint& t) {
  const double x = p.x + t.x, y = p.y + t.y;
  const FNum fx = bounded(x, (p.ex + t.ex + kU * std::fabs(x)) * kGrow + kEta);
  const FNum fy = bounded(y, (p.ey + t.ey + kU * std::fabs(y)) * kGrow + kEta);
  return {fx.x, fy.x, fx.e, fy.e};
}

FPoint midpoint(const FPoint& a, const FPoint& b) {
  const double x = (a.x + b.x) / 2, y = (a.y + b.y) / 2;
  const FNum fx = bounded(x, ((a.ex + b.ex) / 2 + kU * std::fabs(x)) * kGrow + kEta);
  const FNum fy = bounded(y, ((a.ey + b.ey) / 2 + kU * std::fabs(y)) * kGrow + kEta);
  return {fx.x, fy.x, fx.e, fy.e};
}

int cmp(double a, double ea, double b, double eb) {
  const double d = a - b;  // exact sign when both images are exact (round to nearest)
  if (ea == 0 && eb == 0) {
    if (std::isnan(d)) return kUnknown;
    return (d > 0) - (d < 0);
  }
  const double bound = (ea + eb + kU * std::fabs(d)) * kGrow + kEta;
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return kUnknown;
}

int orient(const FPoint& a, const FPoint& b, const FPoint& c) {
  double e1, e2, e3, e4;
  const double d1 = diff(b.x, a.x, b.ex, a.ex, e1), d2 = diff(c.y, a.y, c.ey, a.ey, e2);
  const double d3 = diff(b.y, a.y, b.ey, a.ey, e3), d4 = diff(c.x, a.x, c.ex, a.ex, e4);
  return sign_of(d1, e1, d2, e2, d3, e3, d4, e4, true);
}

int cross(const FPoint& u, const FPoint& v) { return sign_of(u.x, u.ex, v.y, v.ey, u.y, u.ey, v.x, v.ex, true); }
int dot(const FPoint& u, const FPoint& v) { return sign_of(u.x, u.ex, v.x, v.ex, u.y, u.ey, v.y, v.ey, false); }

int on_segment(const FPoint& p, const FPoint& s0, const FPoint& s1) {
  const FBox sb = box(s0, s1), pb = box(p);
  if (!meet(sb, pb)) return 0;
  const int o = orient(s0, s1, p);
  return o == 1 || o == -1 ? 0 : kUnknown;
}

FBox box(const FPoint& p) { return {lo(p.x, p.ex), lo(p.y, p.ey), hi(p.x, p.ex), hi(p.y, p.ey)}; }
FBox box(const FPoint& a, const FPoint& b) { return join(box(a), box(b)); }
FBox box(const Point2& p) { return box(approx(p)); }
FBox box(const Point2& a, const Point2& b) { return join(box(a), box(b)); }
FBox box(const Ring& r) {
  FBox out{kInf, kInf, -kInf, -kInf};
  for (const Point2& p : r) out = join(out, box(p));
  return out;
}

int orientation(const Point2& a, const Point2& b, const Point2& c, const FPoint& fa, const FPoint& fb,
                const FPoint& fc) {
  const int s = orient(fa, fb, fc);
  if (s != kUnknown) return s;
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

}  // namespace packoracle::fk
