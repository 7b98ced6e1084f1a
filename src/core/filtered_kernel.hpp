// The one floating-point filter of packoracle (issue #14 "one filtered exact kernel"; proof in
// docs/filtered_kernel.md). Every filtered sign in src/ goes through this module.
// Number model: an exact rational v is cached as an FNum {x, e} with the proven bound |v − x| ≤ e,
// or x = NaN when v is outside the filter's range. A filter answers a sign only when that bound
// proves it; otherwise it answers kUnknown and the caller decides exactly in GMP.
// Range (docs/filtered_kernel.md §2): |v| < 2^-480 is cached as 0 ± 2^-480; |v| ≥ 2^479 is NaN
// (every filter answers kUnknown, every box is unbounded); in between x = mpq_get_d(v) (truncation,
// e = 2^-52|x|, or e = 0 when v is a double). Arithmetic: IEEE binary64, round to nearest (no
// -ffast-math, no x87 extended precision).
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "packoracle/shape.hpp"

namespace packoracle::fk {

constexpr int kUnknown = 2;  // "the filter cannot tell"

struct FNum {
  double x, e;  // |v − x| ≤ e, or x is NaN
};
struct FPoint {
  double x, y, ex, ey;  // |p.x − x| ≤ ex, |p.y − y| ≤ ey (or NaN)
};
// Outward-rounded box: contains the exact point / ring (±inf where a coordinate is out of range).
struct FBox {
  double x0, y0, x1, y1;
};

FNum approx(const Rational& v);
FPoint approx(const Point2& p);
// Image of the exact vector b − a (from the exact values, not from the cached doubles).
FPoint approx_diff(const Point2& a, const Point2& b);
FBox box(const Point2& p);
FBox box(const Point2& a, const Point2& b);
FBox box(const Ring& r);
// Filter, then exact: the orientation sign the predicates use.
int orientation(const Point2& a, const Point2& b, const Point2& c, const FPoint& fa, const FPoint& fb,
                const FPoint& fc);

inline FBox join(const FBox& a, const FBox& b) {
  return {std::fmin(a.x0, b.x0), std::fmin(a.y0, b.y0), std::fmax(a.x1, b.x1), std::fmax(a.y1, b.y1)};
}
inline bool meet(const FBox& a, const FBox& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// ---- hot paths, inline (constants and derivation: docs/filtered_kernel.md §2–5) ----------------
namespace detail {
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
// one step to the next double toward −∞ / +∞ (= std::nextafter for finite t, inlined: it is on the
// NFP probe path); ±inf stay
inline double step_down(double t) {
  if (!(std::fabs(t) <= std::numeric_limits<double>::max())) return t;
  if (t == 0) return -0x1p-1074;
  std::uint64_t b;
  std::memcpy(&b, &t, sizeof b);
  b = t > 0 ? b - 1 : b + 1;
  std::memcpy(&t, &b, sizeof b);
  return t;
}
inline double step_up(double t) { return -step_down(-t); }
inline double lo(double x, double e) {
  if (std::isnan(x)) return -kInf;
  return e == 0 ? x : step_down(x - e);
}
inline double hi(double x, double e) {
  if (std::isnan(x)) return kInf;
  return e == 0 ? x : step_up(x + e);
}
}  // namespace detail


// Outward-rounded box of an image (§5).
inline FBox box(const FPoint& p) {
  return {detail::lo(p.x, p.ex), detail::lo(p.y, p.ey), detail::hi(p.x, p.ex), detail::hi(p.y, p.ey)};
}
inline FBox box(const FPoint& a, const FPoint& b) { return join(box(a), box(b)); }
// b grown by g ≥ 0 on every side, outward-rounded (g a double ≥ the exact amount, e.g. from upper()).
inline FBox grow(const FBox& b, double g) {
  if (g == 0) return b;
  return {detail::step_down(b.x0 - g), detail::step_down(b.y0 - g), detail::step_up(b.x1 + g), detail::step_up(b.y1 + g)};
}
// A double ≥ v (+inf when v is outside the filter's range).
inline double upper(const Rational& v) {
  const FNum f = approx(v);
  return detail::hi(f.x, f.e);
}

// A double ≤ v (−inf when v is outside the filter's range; issue #12 goal B, certify's rectangle filter).
inline double lower(const Rational& v) {
  const FNum f = approx(v);
  return detail::lo(f.x, f.e);
}

// Images of p + t and of (a + b)/2 from the images of p, t, a, b (§5).
inline FPoint translate(const FPoint& p, const FPoint& t) {
  const double x = p.x + t.x, y = p.y + t.y;
  const FNum fx = detail::bounded(x, (p.ex + t.ex + detail::kU * std::fabs(x)) * detail::kGrow + detail::kEta);
  const FNum fy = detail::bounded(y, (p.ey + t.ey + detail::kU * std::fabs(y)) * detail::kGrow + detail::kEta);
  return {fx.x, fy.x, fx.e, fy.e};
}

inline FPoint midpoint(const FPoint& a, const FPoint& b) {
  const double x = (a.x + b.x) / 2, y = (a.y + b.y) / 2;
  const FNum fx = detail::bounded(x, ((a.ex + b.ex) / 2 + detail::kU * std::fabs(x)) * detail::kGrow + detail::kEta);
  const FNum fy = detail::bounded(y, ((a.ey + b.ey) / 2 + detail::kU * std::fabs(y)) * detail::kGrow + detail::kEta);
  return {fx.x, fy.x, fx.e, fy.e};
}

// sign(a − b) ∈ {−1, 0, 1}, or kUnknown. Answers 0 only when both are exact (e = 0).
inline int cmp(double a, double ea, double b, double eb) {
  const double d = a - b;  // exact sign when both images are exact (round to nearest)
  if (ea == 0 && eb == 0) {
    if (std::isnan(d)) return kUnknown;
    return (d > 0) - (d < 0);
  }
  const double bound = (ea + eb + detail::kU * std::fabs(d)) * detail::kGrow + detail::kEta;
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return kUnknown;
}

inline int cmp_x(const FPoint& a, const FPoint& b) { return cmp(a.x, a.ex, b.x, b.ex); }
inline int cmp_y(const FPoint& a, const FPoint& b) { return cmp(a.y, a.ey, b.y, b.ey); }

// sign of det |b − a, c − a| ∈ {−1, 1}, or kUnknown (a zero determinant is never certified).
inline int orient(const FPoint& a, const FPoint& b, const FPoint& c) {
  double e1, e2, e3, e4;
  const double d1 = detail::diff(b.x, a.x, b.ex, a.ex, e1), d2 = detail::diff(c.y, a.y, c.ey, a.ey, e2);
  const double d3 = detail::diff(b.y, a.y, b.ey, a.ey, e3), d4 = detail::diff(c.x, a.x, c.ex, a.ex, e4);
  return detail::sign_of(d1, e1, d2, e2, d3, e3, d4, e4, true);
}

// signs of u.x·v.y − u.y·v.x and u.x·v.x + u.y·v.y for exact vectors u, v, or kUnknown.
inline int cross(const FPoint& u, const FPoint& v) {
  return detail::sign_of(u.x, u.ex, v.y, v.ey, u.y, u.ey, v.x, v.ex, true);
}
inline int dot(const FPoint& u, const FPoint& v) {
  return detail::sign_of(u.x, u.ex, v.x, v.ex, u.y, u.ey, v.y, v.ey, false);
}

// p on the closed segment [s0, s1]: 0 (certainly not) or kUnknown.
inline int on_segment(const FPoint& p, const FPoint& s0, const FPoint& s1) {
  const FBox sb = box(s0, s1), pb = box(p);
  if (!meet(sb, pb)) return 0;
  const int o = orient(s0, s1, p);
  return o == 1 || o == -1 ? 0 : kUnknown;
}

// ---- image arithmetic and 3D signs (issue #12; derivation: docs/filtered_kernel.md §8) ---------
// Images of A + B, A − B, A·B from images of A and B (running error bound). Any NaN or overflow
// makes the bound NaN or +inf, so sign() answers kUnknown.
inline FNum add(const FNum& a, const FNum& b) {
  const double s = a.x + b.x;
  return {s, (a.e + b.e + detail::kU * std::fabs(s)) * detail::kGrow + detail::kEta};
}
inline FNum sub(const FNum& a, const FNum& b) {
  const double s = a.x - b.x;
  return {s, (a.e + b.e + detail::kU * std::fabs(s)) * detail::kGrow + detail::kEta};
}
inline FNum mul(const FNum& a, const FNum& b) {
  const double p = a.x * b.x;
  return {p, (std::fabs(a.x) * b.e + std::fabs(b.x) * a.e + a.e * b.e + detail::kU * std::fabs(p)) * detail::kGrow +
                 detail::kEta};
}
// Sign of the exact value behind an image: ±1, or kUnknown (a zero is never certified: e ≥ kEta).
inline int sign(const FNum& v) {
  if (v.x > v.e) return 1;  // false when x or e is NaN or e = +inf
  if (v.x < -v.e) return -1;
  return kUnknown;
}
// Outward-rounded ends of an image: lower(v) ≤ V ≤ upper(v) (±inf for NaN).
inline double lower(const FNum& v) { return detail::lo(v.x, v.e); }
inline double upper(const FNum& v) { return detail::hi(v.x, v.e); }

struct FVec3 {
  FNum x, y, z;  // images of the three exact coordinates
};
inline FVec3 sub(const FVec3& a, const FVec3& b) { return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)}; }
inline FVec3 cross(const FVec3& a, const FVec3& b) {
  return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)), sub(mul(a.x, b.y), mul(a.y, b.x))};
}
inline FNum dot(const FVec3& a, const FVec3& b) { return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z)); }
// sign of det[b − a, c − a, d − a] = ((b − a) × (c − a))·(d − a) ∈ {−1, 1}, or kUnknown.
inline int orient3(const FVec3& a, const FVec3& b, const FVec3& c, const FVec3& d) {
  return sign(dot(cross(sub(b, a), sub(c, a)), sub(d, a)));
}

// ---- mesh-check self-intersection filter (issue #12; docs/filtered_kernel.md §10) ----
// Image of the projection of p that drops coordinate `axis` (0: (y, z), 1: (z, x), 2: (x, y)), so
// orient() of projected points has the sign of the normal's `axis` component. Exact: no rounding.
inline FPoint project(const FVec3& p, int axis) {
  if (axis == 0) return {p.y.x, p.z.x, p.y.e, p.z.e};
  if (axis == 1) return {p.z.x, p.x.x, p.z.e, p.x.e};
  return {p.x.x, p.y.x, p.x.e, p.y.e};
}
// Side of p relative to the plane through a with normal image n: sign of n·(p − a) ∈ {−1, 1}, or
// kUnknown (= orient3(a, b, c, p) when n is the image of (b − a) × (c − a)).
inline int side(const FVec3& n, const FVec3& a, const FVec3& p) { return sign(dot(n, sub(p, a))); }
// ---- end of the mesh-check block ----------------------------------------------------------------

}  // namespace packoracle::fk
