// Orders, lexicographic minima and the rational rotation of the exact nester (issue #8 §1.5,
// docs/nest.md §2–3). Number model: exact rationals; the perimeter key of the order (a sum of
// square roots) is compared in double: an order is a heuristic choice, never a verdict, and the
// double computation is deterministic.
#include <algorithm>
#include <cmath>
#include <random>

#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal_types.hpp"

namespace packoracle::nest {

namespace detail {

bool rule_less(Rule rule, const Point2& a, const Point2& b) {
  return rule == Rule::yx ? bottom_left_less(a, b) : lex_less(a, b);
}

bool region_lexmin(const Region& r, Rule rule, Point2& out) {
  bool found = false;
  auto consider = [&](const Point2& p) {
    if (!found || rule_less(rule, p, out)) out = p, found = true;
  };
  for (const Polygon& f : r.faces) {
    for (const Point2& v : f.outer) consider(v);
    for (const Ring& h : f.holes)
      for (const Point2& v : h) consider(v);
  }
  for (const Segment2& e : r.edges) consider(e.a), consider(e.b);
  for (const Point2& p : r.points) consider(p);
  return found;
}

int dimension_at(const Region& r, const Point2& p) {
  for (const Polygon& f : r.faces)
    if (locate(p, f) != Location::outside) return 2;
  for (const Segment2& e : r.edges)
    if (on_segment(p, e.a, e.b)) return 1;
  return 0;
}

namespace {

double perimeter(const Polygon& p) {
  double s = 0;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      s += std::hypot(to_double(b.x - a.x), to_double(b.y - a.y));
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return s;
}

Rational longest_edge2(const Polygon& p) {
  Rational best = 0;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      const Rational d = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
      if (d > best) best = d;
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return best;
}

}  // namespace

std::vector<PartRef> make_order(const certify::Layout& inst, OrderKind k, unsigned long long seed) {
  const size_t n = inst.items.size();
  std::vector<size_t> types(n);
  for (size_t i = 0; i < n; ++i) types[i] = i;
  auto by_rational = [&](auto key) {
    std::vector<Rational> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = key(inst.items[i].shape);
    std::stable_sort(types.begin(), types.end(), [&](size_t a, size_t b) { return v[a] > v[b]; });
  };
  switch (k) {
    case OrderKind::area: by_rational([](const Polygon& p) { return area(p); }); break;
    case OrderKind::bbox_area:
      by_rational([](const Polygon& p) {
        const Box2 b = bounding_box(p);
        return Rational((b.max.x - b.min.x) * (b.max.y - b.min.y));
      });
      break;
    case OrderKind::longest_edge: by_rational(longest_edge2); break;
    case OrderKind::perimeter: {
      std::vector<double> v(n);
      for (size_t i = 0; i < n; ++i) v[i] = perimeter(inst.items[i].shape);
      std::stable_sort(types.begin(), types.end(), [&](size_t a, size_t b) { return v[a] > v[b]; });
      break;
    }
    case OrderKind::shuffle: break;
  }
  std::vector<PartRef> out;
  for (size_t t : types)
    for (long c = 0; c < inst.items[t].demand; ++c) out.push_back({t, c});
  if (k == OrderKind::shuffle) {
    // Fisher–Yates with mt19937_64 (its output sequence is fixed by the standard); the index is
    // drawn by rejection, so no library distribution (implementation-defined) is involved.
    std::mt19937_64 g(seed);
    for (size_t i = out.size(); i > 1; --i) {
      const unsigned long long range = i, limit = ~0ULL - (~0ULL % range);
      unsigned long long x;
      do x = g();
      while (x >= limit);
      std::swap(out[i - 1], out[static_cast<size_t>(x % range)]);
    }
  }
  return out;
}

}  // namespace detail

// θ = 90k + φ with φ ∈ (−45, 45]; t = round(tan(φ/2)·2^bits)/2^bits from a rigorous enclosure
// [lo, hi] ∋ tan(φ/2) = sin φ / (1 + cos φ) (MPFR cos/sin, certify::trig_enclosure); then the
// realised residual angle 2·atan(t) differs from φ by ≤ 2·|t − tan(φ/2)| ≤ 2·max(|t − lo|, |t − hi|)
// (atan is 1-Lipschitz). docs/nest.md §3.
RationalRotation rational_rotation(const Rational& deg, int bits) {
  RationalRotation r;
  const Rational d = certify::reduce_degrees(deg);
  Rational q = d / 90;
  mpz_class k = q.get_num() / q.get_den();  // floor (d ≥ 0)
  Rational phi = d - Rational(k) * 90;      // [0, 90)
  if (phi > 45) phi -= 90, k += 1;
  r.quarter_turns = static_cast<int>(mpz_class(k % 4).get_si());
  if (phi == 0) {
    static const int c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    r.cos_t = c[r.quarter_turns];
    r.sin_t = s[r.quarter_turns];
    r.error_bound = 0;
    r.exact = true;
    return r;
  }
  const certify::TrigEnclosure e = certify::trig_enclosure(phi, 256);
  // f(s, c) = s / (1 + c) is monotone in each variable on the box (1 + c > 0): extremes at corners
  Rational lo, hi;
  bool first = true;
  for (const Rational& s : {e.sin_lo, e.sin_hi})
    for (const Rational& c : {e.cos_lo, e.cos_hi}) {
      const Rational v = s / (1 + c);
      if (first || v < lo) lo = v;
      if (first || v > hi) hi = v;
      first = false;
    }
  const Rational scale = Rational(mpz_class(1) << bits);
  const Rational mid = (lo + hi) / 2 * scale;
  mpz_class n;
  mpz_fdiv_q(n.get_mpz_t(), mid.get_num_mpz_t(), mid.get_den_mpz_t());  // floor
  if (Rational(n) + Rational(1, 2) <= mid) n += 1;
  Rational t = Rational(n) / scale;
  t.canonicalize();
  const Rational t2 = t * t;
  Rational c0 = (1 - t2) / (1 + t2), s0 = 2 * t / (1 + t2);
  c0.canonicalize();
  s0.canonicalize();
  // apply the quarter turns exactly: (c, s) · i^k
  for (int i = 0; i < r.quarter_turns; ++i) {
    const Rational nc = -s0, ns = c0;
    c0 = nc, s0 = ns;
  }
  r.cos_t = c0;
  r.sin_t = s0;
  const Rational e1 = abs(t - lo), e2 = abs(t - hi);
  r.error_bound = 2 * (e1 > e2 ? e1 : e2);
  r.exact = false;
  return r;
}

}  // namespace packoracle::nest
