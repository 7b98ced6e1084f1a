// Property tests for `certify` (issue #3; issue #14 "tests with teeth"). Generators reach the
// hard cases: touching, ulp-nudged and 10^-30-nudged pairs, binary64-read coordinates, offsets
// up to 2^46. Oracles independent of the certifier:
//  * quarter turns: the placed polygons are rotated by hand here, and the CGAL Boolean
//    intersection area (booleans.hpp) decides overlap; touching = closed sets meet otherwise;
//  * irrational angles: a flat exact item at a gap g above the TRUE top of a rotated rectangle,
//    the top computed with MPFR at 4·bits + 256 bits, so the truth is sign(g) by construction;
//    the verdict must be that truth or undecided, never the opposite.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>
#include <mpfr.h>

#include <cmath>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;

namespace {

Polygon base_shape(int kind) {
  auto P = [](long x, long y) { return Point2{Rational(x), Rational(y)}; };
  switch (kind) {
    case 0: return make_polygon({P(0, 0), P(1, 0), P(1, 1), P(0, 1)}, {});
    case 1: return make_polygon({P(0, 0), P(2, 0), P(2, 1), P(0, 1)}, {});
    case 2: return make_polygon({P(0, 0), P(2, 0), P(0, 2)}, {});
    default: return make_polygon({P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)}, {});  // L
  }
}

// Independent quarter-turn rotation (x, y) -> (-y, x), k times, then translation.
Polygon place_by_hand(const Polygon& s, int k, const Point2& t) {
  auto map = [&](const Ring& r) {
    Ring o;
    for (Point2 p : r) {
      for (int i = 0; i < k; ++i) p = {-p.y, p.x};
      o.push_back({p.x + t.x, p.y + t.y});
    }
    return o;
  };
  Polygon out;
  out.outer = map(s.outer);
  for (const Ring& h : s.holes) out.holes.push_back(map(h));
  return out;
}

Box2 box_of(const Polygon& p) { return bounding_box(p); }

// Large offsets, binary64-read.
Rational offset() {
  switch (*rc::gen::inRange(0, 4)) {
    case 0: return Rational(0);
    case 1: return Rational(*rc::gen::inRange(-1000, 1000)) / 8;
    case 2: return Rational(std::ldexp(1.0, 46) + *rc::gen::inRange(0, 1000) * 0.5);  // 2^46 + k/2
    default: return Rational(*rc::gen::inRange(-1000000, 1000000) * 0.1);          // binary64 of k/10
  }
}

// Nudge: 0 (exact contact), ±1 binary64 ulp at magnitude m, ±10^-30, or ±1/2.
Rational nudge(const Rational& m) {
  const int k = *rc::gen::inRange(0, 7);
  const double md = std::max(1.0, std::fabs(m.get_d()));
  const Rational ulp(std::nextafter(md, INFINITY) - md);
  const Rational tiny("1/1000000000000000000000000000000");
  switch (k) {
    case 0: case 1: return Rational(0);
    case 2: return ulp;
    case 3: return -ulp;
    case 4: return tiny;
    case 5: return -tiny;
    default: return Rational(*rc::gen::inRange(-1, 2), 2);
  }
}

Layout sheet_layout(double half) {
  Layout L;
  L.format = "test";
  L.kind = LayoutKind::sheet;
  Container c;
  const Rational h(half);
  c.shape = make_polygon({{-h, -h}, {h, -h}, {h, h}, {-h, h}}, {});
  c.is_rectangle = true;
  L.containers.push_back(c);
  return L;
}

}  // namespace

TEST_CASE("quarter-turn pairs near touching: verdict equals the Boolean intersection area", "[property]") {
  rc::prop("overlap iff area(A∩B) > 0; touching iff closed sets meet otherwise; exact area printed", [] {
    const int ka = *rc::gen::inRange(0, 4), kb = *rc::gen::inRange(0, 4);
    const int sa = *rc::gen::inRange(0, 4), sb = *rc::gen::inRange(0, 4);
    const Point2 ta{offset(), offset()};
    const Polygon a = place_by_hand(base_shape(sa), ka, ta);
    // b's box put against a's right (or top) side, then nudged
    const Polygon b0 = place_by_hand(base_shape(sb), kb, {Rational(0), Rational(0)});
    const Box2 ba = box_of(a), bb = box_of(b0);
    const bool right = *rc::gen::inRange(0, 2) == 0;
    const Rational slide(*rc::gen::inRange(-2, 3), 2);
    Point2 tb = right ? Point2{ba.max.x - bb.min.x + nudge(ba.max.x), ba.min.y - bb.min.y + slide}
                      : Point2{ba.min.x - bb.min.x + slide, ba.max.y - bb.min.y + nudge(ba.max.y)};
    const Polygon b = place_by_hand(base_shape(sb), kb, tb);

    Layout L = sheet_layout(1e15);
    for (int s : {sa, sb}) {
      ItemType t;
      t.id = std::to_string(L.items.size());
      t.shape = base_shape(s);
      L.items.push_back(t);
    }
    Placement pa, pb;
    pa.item = 0, pa.rotation_deg = 90 * ka - 360, pa.translation = ta;  // -360: mod 360 on the way
    pb.item = 1, pb.rotation_deg = 90 * kb + 720, pb.translation = tb;
    L.placements = {pa, pb};
    const Report r = certify::certify(L, Options{});
    const Rational area = intersection_area(a, b);
    const bool overlap = area > 0;
    RC_TAG(overlap ? "overlap" : intersects(a, b) ? "touching" : "apart");
    RC_ASSERT(r.verdict == (overlap ? Verdict::infeasible : Verdict::feasible));
    RC_ASSERT((r.overlapping_pairs == 1) == overlap);
    RC_ASSERT((r.touching_pairs == 1) == (!overlap && intersects(a, b)));
    if (overlap) RC_ASSERT(std::get<Rational>(std::get<OverlapViolation>(r.violations.at(0)).area) == area);
  });
}

TEST_CASE("rotated item below an exact flat item at a known gap: never the opposite verdict", "[property][rotation]") {
  rc::prop("gap > 0: feasible or undecided; gap < 0: infeasible or undecided", [] {
    // "hard" half: 64 bits, within 3 degrees of 0 or 180, a tall thin rectangle, |gap| 1e-14..1e-19:
    // there h_s << h_c and the true top moves by ~h_c·h, the regime where the former radius
    // (3/2)(h_c|x| + h_s|y|) was too small (issue #14 item 1)
    const bool hard = *rc::gen::inRange(0, 2) == 0;
    static const int kBits[] = {64, 96, 256};
    const int bits = hard ? 64 : kBits[*rc::gen::inRange(0, 3)];
    int ideg = hard ? 1800 * *rc::gen::inRange(-1, 2) + *rc::gen::inRange(-30, 31) : *rc::gen::inRange(-3599, 3600);
    if (ideg % 900 == 0) ideg += 1;
    const Rational deg = *rc::gen::inRange(0, 2) ? Rational(ideg, 10) : Rational(ideg / 10.0);  // decimal or binary64 angle
    const long w = hard ? 1 : *rc::gen::inRange(1, 5);
    const long h = hard ? *rc::gen::inRange(10000, 2000000) : *rc::gen::inRange(1, 2000000);
    const Point2 t{offset(), offset()};
    // the true top: max over the 4 corners of sin·x + cos·y + t_y, at high precision
    const mpfr_prec_t prec = 4 * bits + 256;
    mpfr_t pi, x, c, s, y, best_y, best_x, yx;
    mpfr_inits2(prec, pi, x, c, s, y, best_y, best_x, yx, static_cast<mpfr_ptr>(nullptr));
    mpfr_const_pi(pi, MPFR_RNDN);
    const Rational ratio = deg / 180;
    mpfr_mul_q(x, pi, ratio.get_mpq_t(), MPFR_RNDN);
    mpfr_cos(c, x, MPFR_RNDN);
    mpfr_sin(s, x, MPFR_RNDN);
    bool first = true;
    for (auto [cx, cy] : {std::pair<long, long>{0, 0}, {w, 0}, {w, h}, {0, h}}) {
      mpfr_mul_si(y, s, cx, MPFR_RNDN);
      mpfr_mul_si(yx, c, cy, MPFR_RNDN);
      mpfr_add(y, y, yx, MPFR_RNDN);
      if (first || mpfr_cmp(y, best_y) > 0) {
        mpfr_set(best_y, y, MPFR_RNDN);
        mpfr_mul_si(best_x, c, cx, MPFR_RNDN);
        mpfr_mul_si(yx, s, cy, MPFR_RNDN);
        mpfr_sub(best_x, best_x, yx, MPFR_RNDN);
        first = false;
      }
    }
    Rational top_y, top_x;
    mpfr_get_q(top_y.get_mpq_t(), best_y);
    mpfr_get_q(top_x.get_mpq_t(), best_x);
    mpfr_clears(pi, x, c, s, y, best_y, best_x, yx, static_cast<mpfr_ptr>(nullptr));
    top_y += t.y, top_x += t.x;
    // gap g = ±10^-k (k up to 40: far below the enclosure at 64 bits, far above the oracle error)
    Rational g(1);
    for (int k = hard ? *rc::gen::inRange(14, 20) : *rc::gen::inRange(0, 41); k > 0; --k) g /= 10;
    if (*rc::gen::inRange(0, 2)) g = -g;
    Rational bottom = top_y + g;
    if (*rc::gen::inRange(0, 3) == 0) bottom = Rational(bottom.get_d());  // binary64-read bottom
    const Rational gap = bottom - top_y;  // the oracle's error is < 2^-(prec-64)·(h + |t|)
    const Rational err = Rational(std::ldexp(static_cast<double>(h + w) + std::fabs(t.x.get_d()) + std::fabs(t.y.get_d()) + 1, -static_cast<int>(prec) + 64));
    RC_PRE(abs(gap) > err);
    RC_TAG(sgn(gap) > 0 ? "gap" : "overlap");

    Layout L = sheet_layout(1e15);
    ItemType rect;
    rect.id = "rect";
    rect.shape = make_polygon({{Rational(0), Rational(0)}, {Rational(w), Rational(0)}, {Rational(w), Rational(h)}, {Rational(0), Rational(h)}}, {});
    ItemType flat;
    flat.id = "flat";
    const Rational x0 = top_x - 1, x1 = top_x + 1;
    flat.shape = make_polygon({{x0, bottom}, {x1, bottom}, {x1, bottom + 1}, {x0, bottom + 1}}, {});
    L.items = {rect, flat};
    Placement pr, pf;
    pr.item = 0, pr.rotation_deg = deg, pr.translation = t;
    pf.item = 1;
    L.placements = {pr, pf};
    Options opt;
    opt.mpfr_bits = bits;
    const Report r = certify::certify(L, opt);
    RC_TAG(to_string(r.verdict));
    if (sgn(gap) > 0) RC_ASSERT(r.verdict != Verdict::infeasible);
    else RC_ASSERT(r.verdict != Verdict::feasible);
    // a decided overlap prints an area enclosure, never a bare p/q (issue #14 item 1)
    if (r.verdict == Verdict::infeasible) {
      const Measure& m = std::get<OverlapViolation>(r.violations.at(0)).area;
      RC_ASSERT(std::holds_alternative<Enclosure>(m));
      // the true overlap is the corner triangle: the corner is a right angle whose edges leave
      // at α and 90° − α below the horizontal (α = θ mod 90°), depth d = −gap, area d²/sin 2α
      // while the triangle stays within the flat item and the rectangle's edges (by hand)
      const double alpha = std::fmod(std::fmod(deg.get_d(), 90) + 90, 90) * M_PI / 180;
      const double d = -gap.get_d();
      if (d / std::sin(alpha) < 1 && d / std::cos(alpha) < 1) {
        const double truth = d * d / std::sin(2 * alpha);
        RC_ASSERT(std::get<Enclosure>(m).lower.get_d() <= truth * (1 + 1e-9));
        RC_ASSERT(std::get<Enclosure>(m).upper.get_d() >= truth * (1 - 1e-9));
        RC_TAG("area checked");
      }
    }
  });
}
