// Crack recovery restricted to where cracks can be (issue #12, docs/nfp_ifp.md §2.6): a generated
// family of exact slot / hole fits at non-dyadic scales and slanted (Pythagorean) rotations, where
// crack edges and isolated crack points MUST be found. Oracles independent of the candidate
// selection: hand-derived crack locations checked with the direct overlap test
// (interiors_overlap) and the arrangement reference nfp_reference (all convolution segments, every
// cell classified).
#include <catch2/catch.hpp>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;

namespace {

// p ↦ R (s p) + t, R = [[c, −n], [n, c]] with c² + n² = 1 (exact rotation)
struct Xf {
  Rational s, c, n;
  Point2 t;
  Point2 operator()(const Point2& p) const {
    const Rational x = s * p.x, y = s * p.y;
    return {c * x - n * y + t.x, n * x + c * y + t.y};
  }
  Ring operator()(const Ring& r) const {
    Ring o;
    for (const Point2& p : r) o.push_back((*this)(p));
    return o;
  }
  Point2 vec(const Point2& v) const { return {c * s * v.x - n * s * v.y, n * s * v.x + c * s * v.y}; }
};

Polygon poly(const Xf& f, const Ring& outer, std::vector<Ring> holes = {}) {
  for (Ring& h : holes) h = f(h);
  return make_polygon(f(outer), std::move(holes));
}

bool overlaps(const Polygon& a, const Polygon& b, const Point2& p) { return interiors_overlap(a, translated(b, p)).has_value(); }
bool on_crack_edge(const Nfp& n, const Point2& p) {
  for (const Segment2& s : n.crack_edges)
    if (on_segment(p, s.a, s.b)) return true;
  return false;
}
bool same_edges(const std::vector<Segment2>& p, const std::vector<Segment2>& q) {
  if (p.size() != q.size()) return false;
  for (size_t i = 0; i < p.size(); ++i)
    if (!(p[i].a == q[i].a) || !(p[i].b == q[i].b)) return false;
  return true;
}
bool is_crack_point(const Nfp& n, const Point2& p) {
  for (const Point2& q : n.crack_points)
    if (q == p) return true;
  return false;
}

void check_reference(const Polygon& a, const Polygon& b, const Nfp& f) {
  const Nfp r = nfp_reference(a, b);
  CHECK(difference(f.closure, r.closure).empty());
  CHECK(difference(r.closure, f.closure).empty());
  CHECK(same_edges(f.crack_edges, r.crack_edges));
  CHECK(f.crack_points == r.crack_points);
}

const std::vector<Xf>& transforms() {
  static const std::vector<Xf> xs = {
      {Rational(1, 3), 1, 0, {Rational(1, 7), Rational(-2, 9)}},
      {Rational(2, 7), Rational(3, 5), Rational(4, 5), {Rational(5, 3), Rational(1, 11)}},
      {Rational(5, 11), Rational(-5, 13), Rational(12, 13), {0, 0}},
      {Rational(3, 10), Rational(-8, 17), Rational(-15, 17), {Rational(-7, 3), Rational(10, 7)}},
  };
  return xs;
}

}  // namespace

TEST_CASE("nfp cracks: tab sliding in a slot of its exact width (non-dyadic scales, slanted)", "[nfp][cracks]") {
  // A: [0,5]×[0,3] with the slot [2,2+w]×[1,3] open at the top, the block right of it cut down to
  // height h; B: the tab [0,w]×[0,4]. Crack: B's bottom-left corner runs along x = 2, y ∈ [1, h]
  // (B+t fits the slot; above, it leaves it). With h = 5/2 the two walls give collinear antiparallel
  // convolution segments of different lengths (no segment carries both orientations itself).
  for (const Rational h : {Rational(3), Rational(5, 2)})
    for (const Rational w : {Rational(1), Rational(2, 3), Rational(5, 7)})
      for (const Xf& f : transforms()) {
        const Polygon a = poly(f, {{0, 0}, {5, 0}, {5, h}, {2 + w, h}, {2 + w, 1}, {2, 1}, {2, 3}, {0, 3}});
        const Polygon b = poly(f, {{0, 0}, {w, 0}, {w, 4}, {0, 4}});
        const Nfp n = nfp(a, b);
        INFO("h = " << to_string(h) << ", w = " << to_string(w) << ", scale " << to_string(f.s) << ", cos "
                    << to_string(f.c));
        // hand-derived: translations f.vec((2, y)) for y ∈ [1, h] are cracks (no overlap, inside closure)
        for (const Rational y : {Rational(1), Rational(3, 2), Rational(7, 3), h}) {
          const Point2 t = f.vec({2, y});
          CHECK_FALSE(overlaps(a, b, t));
          CHECK(on_crack_edge(n, t));
        }
        CHECK(overlaps(a, b, f.vec({2, Rational(1, 2)})));  // below: B pokes into the slot floor
        CHECK_FALSE(on_crack_edge(n, f.vec({2, Rational(7, 2)})));  // above: B is free, outside the closure
        if (h < 3) CHECK_FALSE(on_crack_edge(n, f.vec({2, Rational(11, 4)})));  // free to the right: ∂closure
        check_reference(a, b, n);
      }
}

TEST_CASE("nfp cracks: isolated points from vertex-edge contacts only, no antiparallel pair", "[nfp][cracks]") {
  // Triangle hole T = (0,0),(6,0),(0,6) in [-2,8]²; B = the triangle inscribed with a vertex on each
  // edge of T at a third of it: (2,0), (4,2), (0,4). Three convex-vertex-on-edge contacts with normals
  // 120° apart and no two parallel: B is locked, t = 0 is an isolated crack point.
  for (const Xf& f : transforms()) {
    const Polygon a = poly(f, {{-2, -2}, {8, -2}, {8, 8}, {-2, 8}}, {{{0, 0}, {0, 6}, {6, 0}}});
    const Polygon b = poly(f, {{2, 0}, {4, 2}, {0, 4}});
    const Nfp n = nfp(a, b);
    INFO("scale " << to_string(f.s) << ", cos " << to_string(f.c));
    CHECK_FALSE(overlaps(a, b, {0, 0}));
    CHECK(is_crack_point(n, {0, 0}));
    for (const Point2& d : {Point2{1, 0}, Point2{0, 1}, Point2{-1, -1}, Point2{-1, 2}})
      CHECK(overlaps(a, b, f.vec({d.x / 1000, d.y / 1000})));
    check_reference(a, b, n);
  }
}

TEST_CASE("nfp cracks: diamond locked in a square hole; square filling a square hole", "[nfp][cracks]") {
  for (const Xf& f : transforms()) {
    INFO("scale " << to_string(f.s) << ", cos " << to_string(f.c));
    const Polygon a = poly(f, {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}, {{{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}});
    const Polygon diamond = poly(f, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}});  // vertices on the hole's edges
    const Nfp n = nfp(a, diamond);
    CHECK_FALSE(overlaps(a, diamond, {0, 0}));
    CHECK(is_crack_point(n, {0, 0}));
    check_reference(a, diamond, n);
    const Polygon sq = poly(f, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
    const Nfp m = nfp(a, sq);
    const Point2 fit = f.vec({-1, -1});  // sq + fit is the hole
    CHECK_FALSE(overlaps(a, sq, fit));
    CHECK(is_crack_point(m, fit));
    check_reference(a, sq, m);
  }
}

TEST_CASE("nfp cracks: comb of exact-width slots, restricted == all pieces classified == reference", "[nfp][cracks]") {
  // teeth [2i, 2i+1] × [0, 4] on [0, 7] × [−1, 0]; B a slanted-scaled unit square: every slot is a crack
  for (const Xf& f : transforms()) {
    Ring r{{0, -1}, {7, -1}};
    for (int i = 3; i >= 0; --i) {
      r.push_back({2 * i + 1, 4});
      r.push_back({2 * i, 4});
      if (i > 0) {
        r.push_back({2 * i, 0});
        r.push_back({2 * i - 1, 0});
      }
    }
    const Polygon a = poly(f, r);
    const Polygon b = poly(f, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const Nfp n = nfp(a, b);
    INFO("scale " << to_string(f.s) << ", cos " << to_string(f.c));
    for (int i = 1; i <= 3; ++i) {
      const Point2 t = f.vec({2 * i - 1, 2});  // in slot i
      CHECK_FALSE(overlaps(a, b, t));
      CHECK(on_crack_edge(n, t));
    }
    const Nfp all = detail::nfp_of_set_classify_all({a}, b);
    CHECK(same_edges(n.crack_edges, all.crack_edges));
    CHECK(n.crack_points == all.crack_points);
    check_reference(a, b, n);
  }
}
