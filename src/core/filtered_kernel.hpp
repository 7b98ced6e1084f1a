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
// Images of p + t and of (a + b)/2 from the images of p, t, a, b.
FPoint translate(const FPoint& p, const FPoint& t);
FPoint midpoint(const FPoint& a, const FPoint& b);

// sign(a − b) ∈ {−1, 0, 1}, or kUnknown. Answers 0 only when both are exact (e = 0).
int cmp(double a, double ea, double b, double eb);
inline int cmp_x(const FPoint& a, const FPoint& b) { return cmp(a.x, a.ex, b.x, b.ex); }
inline int cmp_y(const FPoint& a, const FPoint& b) { return cmp(a.y, a.ey, b.y, b.ey); }
// sign of det |b − a, c − a| ∈ {−1, 1}, or kUnknown (a zero determinant is never certified).
int orient(const FPoint& a, const FPoint& b, const FPoint& c);
// signs of u.x·v.y − u.y·v.x and u.x·v.x + u.y·v.y for exact vectors u, v, or kUnknown.
int cross(const FPoint& u, const FPoint& v);
int dot(const FPoint& u, const FPoint& v);
// p on the closed segment [s0, s1]: 0 (certainly not) or kUnknown.
int on_segment(const FPoint& p, const FPoint& s0, const FPoint& s1);

FBox box(const FPoint& p);
FBox box(const FPoint& a, const FPoint& b);
FBox box(const Point2& p);
FBox box(const Point2& a, const Point2& b);
FBox box(const Ring& r);
inline FBox join(const FBox& a, const FBox& b) {
  return {std::fmin(a.x0, b.x0), std::fmin(a.y0, b.y0), std::fmax(a.x1, b.x1), std::fmax(a.y1, b.y1)};
}
inline bool meet(const FBox& a, const FBox& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// Filter, then exact: the signs the predicates use.
int orientation(const Point2& a, const Point2& b, const Point2& c, const FPoint& fa, const FPoint& fb,
                const FPoint& fc);

}  // namespace packoracle::fk
