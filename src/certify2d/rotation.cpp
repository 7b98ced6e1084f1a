// Placement transforms for certification (issue #3, docs/certify2d.md §3).
// Quarter turns are exact (rotated_quarter_turns). Any other angle: θ° → θπ/180 enclosed with
// MPFR directed rounding, then cos/sin enclosed by the 1-Lipschitz bound |cos x − cos x₀| ≤ |x − x₀|.
#include <mpfr.h>

#include <algorithm>

#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"

namespace packoracle::certify {

// floor_mod(deg, 360); an integer angle (the common case) without GMP division (issue #12 goal B).
Rational reduce_degrees(const Rational& deg) {
  if (deg.get_den() == 1 && deg.get_num().fits_slong_p()) {
    const long d = deg.get_num().get_si() % 360;
    return Rational(d < 0 ? d + 360 : d);
  }
  return floor_mod(deg, 360);
}

namespace {

struct Mpfr {
  mpfr_t v;
  explicit Mpfr(int bits) { mpfr_init2(v, bits); }
  ~Mpfr() { mpfr_clear(v); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

Rational to_rational(const mpfr_t x) {
  Rational q;
  mpfr_get_q(q.get_mpq_t(), x);  // exact: every MPFR number is a dyadic rational
  return q;
}

// translated(rotated_quarter_turns(p, k), t) in one pass, without the intermediate polygon
// (issue #12 goal B): the same exact values, each computed in place into its vertex (a pushed
// temporary point would be moved, and a Rational's move allocates).
Polygon quarter_turned_translated(const Polygon& p, int k, const Point2& t) {
  auto map_ring = [&](const Ring& r) {
    Ring o(r.size());
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2& v = r[i];
      Point2& w = o[i];
      switch (k) {
        case 1: w.x = t.x - v.y, w.y = v.x + t.y; break;
        case 2: w.x = t.x - v.x, w.y = t.y - v.y; break;
        case 3: w.x = v.y + t.x, w.y = t.y - v.x; break;
        default: w.x = v.x + t.x, w.y = v.y + t.y; break;
      }
    }
    return o;
  };
  Polygon q;
  q.outer = map_ring(p.outer);
  q.holes.reserve(p.holes.size());
  for (const Ring& h : p.holes) q.holes.push_back(map_ring(h));
  return q;
}

}  // namespace

TrigEnclosure trig_enclosure(const Rational& deg_in, int bits) {
  if (bits < 64 || bits > 100000) throw Error(ErrorCode::invalid_argument, "mpfr precision must be in [64, 100000]");
  const Rational deg = reduce_degrees(deg_in);  // in [0, 360): the radian value is ≥ 0
  // x ∈ [x_lo, x_hi] with x_lo = RNDD(RNDD(π)·θ/180), x_hi = RNDU(RNDU(π)·θ/180), θ ≥ 0.
  Rational ratio = deg / 180;
  Mpfr pi_lo(bits), pi_hi(bits), x_lo(bits), x_hi(bits), c(bits), s(bits), w(bits);
  mpfr_const_pi(pi_lo.v, MPFR_RNDD);
  mpfr_const_pi(pi_hi.v, MPFR_RNDU);
  mpfr_mul_q(x_lo.v, pi_lo.v, ratio.get_mpq_t(), MPFR_RNDD);
  mpfr_mul_q(x_hi.v, pi_hi.v, ratio.get_mpq_t(), MPFR_RNDU);
  mpfr_sub(w.v, x_hi.v, x_lo.v, MPFR_RNDU);  // width of the argument interval
  const Rational width = to_rational(w.v);
  TrigEnclosure e;
  // cos x ∈ [RNDD(cos x_lo) − w, RNDU(cos x_lo) + w]; same for sin (both 1-Lipschitz).
  mpfr_cos(c.v, x_lo.v, MPFR_RNDD);
  e.cos_lo = to_rational(c.v) - width;
  mpfr_cos(c.v, x_lo.v, MPFR_RNDU);
  e.cos_hi = to_rational(c.v) + width;
  mpfr_sin(s.v, x_lo.v, MPFR_RNDD);
  e.sin_lo = to_rational(s.v) - width;
  mpfr_sin(s.v, x_lo.v, MPFR_RNDU);
  e.sin_hi = to_rational(s.v) + width;
  // |cos|, |sin| ≤ 1 always
  e.cos_lo = std::max(e.cos_lo, Rational(-1));
  e.sin_lo = std::max(e.sin_lo, Rational(-1));
  e.cos_hi = std::min(e.cos_hi, Rational(1));
  e.sin_hi = std::min(e.sin_hi, Rational(1));
  return e;
}

PlacedShape place(const Polygon& shape, const Rational& rotation_deg, const Point2& t, int bits) {
  PlacedShape out;
  const Rational r = reduce_degrees(rotation_deg);
  if (r.get_den() == 1 && r.get_num().get_si() % 90 == 0) {  // r ∈ [0, 360): k quarter turns
    out.polygon = quarter_turned_translated(shape, static_cast<int>(r.get_num().get_si() / 90), t);
    return out;
  }
  // Midpoint map M = [[c, −s], [s, c]] with c, s the interval midpoints. M has det c²+s² > 0, so
  // it keeps orientation and simplicity. R_θ − M = [[δc, −δs], [δs, δc]] with |δc| ≤ h_c,
  // |δs| ≤ h_s (half-widths), so for every point p of the shape (issue #14 item 1)
  //   |R_θ p − M p| = √(δc² + δs²)·|p| ≤ (h_c + h_s)(|x| + |y|)   (proofs/smt/rotation_displacement_bound.smt2)
  // and the right side is convex in p, so its maximum over the polygon is at a vertex
  // (proofs/smt/rotation_bound_at_vertices.smt2).
  const TrigEnclosure e = trig_enclosure(r, bits);
  const Rational c = (e.cos_lo + e.cos_hi) / 2, s = (e.sin_lo + e.sin_hi) / 2;
  const Rational hc = (e.cos_hi - e.cos_lo) / 2, hs = (e.sin_hi - e.sin_lo) / 2;
  Rational worst = 0;
  auto map_ring = [&](const Ring& ring) {
    Ring o;
    o.reserve(ring.size());
    for (const Point2& p : ring) {
      o.push_back({c * p.x - s * p.y + t.x, s * p.x + c * p.y + t.y});
      const Rational d = (hc + hs) * (abs(p.x) + abs(p.y));
      if (d > worst) worst = d;
    }
    return o;
  };
  out.polygon.outer = map_ring(shape.outer);
  for (const Ring& h : shape.holes) out.polygon.holes.push_back(map_ring(h));
  out.radius = worst;
  out.exact = false;
  out.enclosure_width = std::max(e.cos_hi - e.cos_lo, e.sin_hi - e.sin_lo);
  return out;
}

}  // namespace packoracle::certify
