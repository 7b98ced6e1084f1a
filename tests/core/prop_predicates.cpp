// Properties of the direct exact predicates against independent oracles (issue #14 "tests with
// teeth"): the exact Boolean intersection area (CGAL, booleans.hpp) decides overlap, and a
// brute-force exact segment–segment distance written here (minimum of a convex quadratic over
// [0,1]², no orientation tests) decides contact and clearance:
//   intersects  ⇔  d(∂A, ∂B) = 0  or  area(A ∩ B) > 0,   clearance² = 0 or d(∂A, ∂B)²,
//   touch       ⇔  intersects  and  area(A ∩ B) = 0.
// Generators: star-shaped integer polygons (collinear edges, exact contacts) moved by half-integer
// offsets, optionally nudged by ±2^-60 or ±10^-40 (near-touching), optionally both shifted by
// 10^15 − 100 (large offsets); segments from near-collinear doubles nudged by ulps.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;

namespace {
const int kDirs[16][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                          {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};

Rational pow10(int k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(k)));
  Rational r = k >= 0 ? Rational(p) : Rational(mpz_class(1), p);
  r.canonicalize();
  return r;
}

// ---- the oracle: exact squared distance of two closed segments by brute force ------------------
Rational dot(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) { return ax * bx + ay * by; }
// min over t ∈ [0,1] of |p − (s0 + t·v)|²: clamp the stationary t
Rational point_seg_d2(const Point2& p, const Point2& s0, const Point2& s1) {
  const Rational vx = s1.x - s0.x, vy = s1.y - s0.y, wx = p.x - s0.x, wy = p.y - s0.y;
  const Rational vv = dot(vx, vy, vx, vy);
  Rational t = dot(wx, wy, vx, vy) / vv;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Rational dx = wx - t * vx, dy = wy - t * vy;
  return dx * dx + dy * dy;
}
// f(s, t) = |a0 + s·u − b0 − t·v|² is convex: its minimum on [0,1]² is the stationary point when
// that lies in the square, else the minimum over the four sides (each a clamped projection).
Rational seg_seg_d2(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  const Rational ux = a1.x - a0.x, uy = a1.y - a0.y, vx = b1.x - b0.x, vy = b1.y - b0.y;
  const Rational wx = a0.x - b0.x, wy = a0.y - b0.y;
  const Rational uu = dot(ux, uy, ux, uy), uv = dot(ux, uy, vx, vy), vv = dot(vx, vy, vx, vy);
  const Rational uw = dot(ux, uy, wx, wy), vw = dot(vx, vy, wx, wy);
  const Rational det = uu * vv - uv * uv;  // ∂f/∂s = ∂f/∂t = 0: [uu −uv; −uv vv]·(s,t) = (−uw, vw)
  if (det != 0) {
    const Rational s = (-uw * vv + uv * vw) / det, t = (uu * vw - uv * uw) / det;
    if (0 <= s && s <= 1 && 0 <= t && t <= 1) {
      const Rational dx = wx + s * ux - t * vx, dy = wy + s * uy - t * vy;
      return dx * dx + dy * dy;
    }
  }
  Rational best = point_seg_d2(a0, b0, b1);
  for (const Rational& c : {point_seg_d2(a1, b0, b1), point_seg_d2(b0, a0, a1), point_seg_d2(b1, a0, a1)})
    if (c < best) best = c;
  return best;
}
std::vector<std::pair<Point2, Point2>> segments(const Polygon& p) {
  std::vector<std::pair<Point2, Point2>> out;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) out.push_back({r[i], r[(i + 1) % r.size()]});
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return out;
}
Rational boundary_d2(const Polygon& a, const Polygon& b) {
  std::optional<Rational> best;
  for (const auto& e : segments(a))
    for (const auto& f : segments(b)) {
      const Rational d = seg_seg_d2(e.first, e.second, f.first, f.second);
      if (!best || d < *best) best = d;
    }
  return *best;
}

// ---- generators --------------------------------------------------------------------------------
// A star-shaped polygon around (cx, cy): one vertex per chosen direction, radius 1..3. Optionally a
// small square hole at the centre (kept only when valid).
rc::Gen<Polygon> gen_polygon() {
  return rc::gen::exec([] {
    const int cx = *rc::gen::inRange(-2, 3), cy = *rc::gen::inRange(-2, 3);
    Ring ring;
    for (int d = 0; d < 16; ++d) {
      if (d % 4 != 0 && !*rc::gen::arbitrary<bool>()) continue;  // keep the 4 axis directions
      const int r = *rc::gen::inRange(1, 4);
      ring.push_back({Rational(cx + r * kDirs[d][0]), Rational(cy + r * kDirs[d][1])});
    }
    std::vector<Ring> holes;
    if (*rc::gen::inRange(0, 3) == 0) {
      const Rational h(1, 2);
      holes.push_back({{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}});
    }
    try {
      return make_polygon(ring, holes);
    } catch (const Error&) {
      return make_polygon(ring, {});
    }
  });
}

// 0, or a nudge off an exact contact: ±2^-60, ±10^-40.
rc::Gen<Rational> gen_eps() {
  return rc::gen::exec([] {
    Rational e60(1);
    mpq_div_2exp(e60.get_mpq_t(), e60.get_mpq_t(), 60);
    const int k = *rc::gen::inRange(0, 6);
    return k == 1 ? e60 : k == 2 ? Rational(-e60) : k == 3 ? pow10(-40) : k == 4 ? Rational(-pow10(-40)) : Rational(0);
  });
}
// Half-integer offset, sometimes nudged off the contact in x and/or y.
rc::Gen<Point2> gen_offset() {
  return rc::gen::exec([] {
    Point2 p{Rational(*rc::gen::inRange(-12, 13), 2), Rational(*rc::gen::inRange(-12, 13), 2)};
    p.x.canonicalize();  // mpq_class(p, q) is not reduced by itself
    p.y.canonicalize();
    p.x += *gen_eps();
    p.y += *gen_eps();
    return p;
  });
}

double nudge(double v, int k) {
  for (; k > 0; --k) v = std::nextafter(v, INFINITY);
  for (; k < 0; ++k) v = std::nextafter(v, -INFINITY);
  return v;
}
// Two segments, the second near the line of the first (ulp nudges of doubles on it).
rc::Gen<std::vector<Point2>> gen_segment_pair() {
  return rc::gen::exec([] {
    auto d = [] { return *rc::gen::inRange(-1000, 1001) / 8.0; };
    const double ax = d(), ay = d(), bx = d(), by = d();
    auto on = [&](double t, int kx, int ky) {
      return Point2{Rational(nudge(ax + t * (bx - ax), kx)), Rational(nudge(ay + t * (by - ay), ky))};
    };
    std::vector<Point2> s{{Rational(ax), Rational(ay)}, {Rational(bx), Rational(by)}};
    for (int i = 0; i < 2; ++i)
      s.push_back(*rc::gen::arbitrary<bool>()
                      ? on(*rc::gen::inRange(-4, 9) / 4.0, *rc::gen::inRange(-2, 3), *rc::gen::inRange(-2, 3))
                      : Point2{Rational(d()), Rational(d())});
    if (*rc::gen::arbitrary<bool>()) {  // large offset: 10^15 − 10^3, exact
      const Rational o = pow10(15) - 1000;
      for (Point2& p : s) p = {p.x + o, p.y - o};
    }
    if (s[2] == s[3]) s[3].x += 1;
    if (s[0] == s[1]) s[1].y += 1;
    return s;
  });
}
}  // namespace

TEST_CASE("property: overlap, touch, intersects, clearance against area and brute-force distance", "[property]") {
  rc::prop("predicates", [] {
    Polygon a = *gen_polygon();
    Polygon b = *gen_polygon();
    Point2 off = *gen_offset();
    if (*rc::gen::arbitrary<bool>()) {  // b's box put against a's right side: touching / near misses
      const Box2 ab = bounding_box(a), bb = bounding_box(b);
      off.x = ab.max.x - bb.min.x + *gen_eps();
      off.y = Rational(*rc::gen::inRange(-4, 5), 2) + *gen_eps();
      off.y.canonicalize();
    }
    b = translated(b, off);
    if (*rc::gen::inRange(0, 4) == 0) {  // both far out: 10^15 − 100
      const Point2 o{pow10(15) - 100, pow10(15) - 100};
      a = translated(a, o);
      b = translated(b, o);
    }
    const Rational area_ab = intersection_area(a, b);
    const Rational d2 = boundary_d2(a, b);
    const bool meet = d2 == 0 || area_ab > 0;
    RC_CLASSIFY(area_ab > 0, "overlap");
    RC_CLASSIFY(meet && area_ab == 0, "touch");
    RC_CLASSIFY(!meet && d2 < Rational(1, 1000), "near miss");
    const auto w = interiors_overlap(a, b);
    RC_ASSERT(bool(w) == (area_ab > 0));
    if (w) {
      RC_ASSERT(locate(*w, a) == Location::inside);
      RC_ASSERT(locate(*w, b) == Location::inside);
    }
    RC_ASSERT(bool(interiors_overlap(b, a)) == bool(w));
    RC_ASSERT(intersects(a, b) == meet);
    RC_ASSERT(touch(a, b) == (meet && area_ab == 0));
    RC_ASSERT(clearance2(a, b) == (meet ? Rational(0) : d2));
  });
}

TEST_CASE("property: segment predicates against the brute-force distance", "[property]") {
  rc::prop("segments", [] {
    const auto s = *gen_segment_pair();
    const Rational d2 = seg_seg_d2(s[0], s[1], s[2], s[3]);
    RC_CLASSIFY(d2 == 0, "meet");
    RC_ASSERT(segments_intersect(s[0], s[1], s[2], s[3]) == (d2 == 0));
    RC_ASSERT(squared_distance(s[0], s[1], s[2], s[3]) == d2);
    RC_ASSERT(on_segment(s[2], s[0], s[1]) == (point_seg_d2(s[2], s[0], s[1]) == 0));
    RC_ASSERT(squared_distance(s[2], s[0], s[1]) == point_seg_d2(s[2], s[0], s[1]));
  });
}

TEST_CASE("property: contains <=> area(B minus A) == 0", "[property]") {
  rc::prop("contains", [] {
    const Polygon a = *gen_polygon();
    const Polygon b = translated(*gen_polygon(), *gen_offset());
    RC_ASSERT(contains(a, b) == difference({b}, {a}).empty());
  });
}
