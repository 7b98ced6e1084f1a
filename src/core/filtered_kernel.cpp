// The filtered exact kernel (issue #14; derivation and constants: docs/filtered_kernel.md).
#include "src/core/filtered_kernel.hpp"

#include <limits>

namespace packoracle::fk {

using detail::kInf;
using detail::kNaN;
using detail::kTiny;

FNum approx(const Rational& v) {
  const double d = v.get_d();  // truncates toward zero
  const double a = std::fabs(d);
  // exact when v is a 53-bit dyadic (denominator 2^j, 1 included)
  auto dyadic53 = [&] {
    const mpz_srcptr n = v.get_num_mpz_t(), q = v.get_den_mpz_t();
    if (mpz_size(n) <= 1 && mpz_size(q) == 1) {  // one-limb case without GMP calls (hot path)
      const mp_limb_t nl = mpz_getlimbn(n, 0), ql = mpz_getlimbn(q, 0);
      return (ql & (ql - 1)) == 0 && nl < (mp_limb_t(1) << 53);
    }
    return mpz_popcount(q) == 1 && mpz_sizeinbase(n, 2) <= 53;
  };
  if (a >= 0x1p-480 && a < 0x1p478) {
    // normal range: |v − d| < ulp(d) ≤ 2^-52 |d|
    if (dyadic53()) return {d, 0};
    return {d, 0x1p-52 * a};
  }
  if (sgn(v) == 0) return {0, 0};
  // outside the fast range: decide by the exact binary exponent, 2^(k−1) < |v| < 2^(k+1)
  const long k = static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 2));
  if (k + 1 <= -480) return {0, kTiny};
  if (k + 1 > 479) return {kNaN, kNaN};
  if (dyadic53()) return {d, 0};
  return {d, 0x1p-52 * a};  // here 2^-481 < |v| < 2^479, so d is normal
}

FPoint approx(const Point2& p) {
  const FNum x = approx(p.x), y = approx(p.y);
  return {x.x, y.x, x.e, y.e};
}

FPoint approx_diff(const Point2& a, const Point2& b) {
  return approx(Point2{b.x - a.x, b.y - a.y});
}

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
