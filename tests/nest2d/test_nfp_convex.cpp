// The convex fast path of the NFP (issue #8 "Benchmarks", issue #12 goal 1; docs/nfp_ifp.md §2.7):
// for convex hole-free A and B, nfp(A, B) is the edge-merge of A and −B with no cracks. Oracles
// independent of the merge: CGAL's general path with the classify-all crack recovery
// (nfp_of_set_classify_all), and the strict convex hull of all vertex sums a_i − b_j.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "packoracle/region.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/nest2d/prop_nfp_gen.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

std::vector<Polygon> canonical(std::vector<Polygon> c) {
  Region r{std::move(c), {}, {}};
  canonicalize(r);
  return r.faces;
}

// strict convex hull of {a_i − b_j}: A ⊕ (−B) for convex A, B, as a canonical ring
std::vector<Polygon> hull_of_sums(const Polygon& a, const Polygon& b) {
  std::vector<Point2> s;
  for (const Point2& p : a.outer)
    for (const Point2& q : b.outer) s.push_back({p.x - q.x, p.y - q.y});
  return canonical({Polygon{convex_hull(s), {}}});
}

// A double in [-r, r] on a 2^-20 grid, or a decimal read as binary64 (0.1 is not 1/10 here).
double gen_double(int r) {
  if (*rc::gen::inRange(0, 2) == 0) return std::ldexp(*rc::gen::inRange(-r * 1048576, r * 1048576 + 1), -20);
  return static_cast<double>(*rc::gen::inRange(-1000 * r, 1000 * r + 1)) / 1000.0;  // binary64 of k/1000
}
Rational nudge(double d) {  // ±0..2 ulp
  const int k = *rc::gen::inRange(-2, 3);
  for (int i = 0; i < std::abs(k); ++i) d = std::nextafter(d, k > 0 ? INFINITY : -INFINITY);
  return Rational(d);
}

// A convex polygon: the exact hull of random points (small integers, binary64-read decimals,
// ulp-nudged copies), optionally a large offset, then straight vertices inserted on some edges
// (exact rational points). Or a sliver triangle of height 2^-40 / one ulp.
rc::Gen<Polygon> gen_convex() {
  return rc::gen::exec([]() {
    const int mode = *rc::gen::inRange(0, 4);
    Ring hull;
    if (mode == 3) {  // sliver
      const double len = gen_double(8);
      const double l = std::abs(len) < 1 ? 1 : std::abs(len);
      const Rational h = *rc::gen::inRange(0, 2) ? Rational(std::ldexp(1.0, -40)) : Rational(Rational(std::nextafter(1.0, 2.0)) - 1);
      hull = {{Rational(0), Rational(0)}, {Rational(l), Rational(0)}, {Rational(l / 2) + frac(*rc::gen::inRange(-2, 3), 7), h}};
    } else {
      {
        std::vector<Point2> pts;
        const int n = *rc::gen::inRange(3, 9);
        for (int i = 0; i < n; ++i) {
          if (mode == 0) pts.push_back({frac(*rc::gen::inRange(-8, 9), 2), frac(*rc::gen::inRange(-8, 9), 2)});
          else pts.push_back({Rational(gen_double(4)), Rational(gen_double(4))});
          if (mode == 2 && i > 0) {  // an ulp-nudged copy of this point: near-collinear hull vertices
            const double x = pts.back().x.get_d(), y = pts.back().y.get_d();
            pts.push_back({nudge(x), nudge(y)});
          }
        }
        hull = convex_hull(pts);
        if (hull.size() < 3) {  // all collinear (RapidCheck's small sizes): add a unit triangle's corners
          pts.push_back({pts[0].x + 1, pts[0].y});
          pts.push_back({pts[0].x, pts[0].y + 1});
          hull = convex_hull(pts);
        }
      }
    }
    if (*rc::gen::inRange(0, 4) == 0) {
      const Rational off = *rc::gen::element(Rational(Rational(std::ldexp(1.0, 40)) + Rational(1, 2)), Rational(1e9), Rational(-123456789, 10));
      for (Point2& p : hull) p = {p.x + off, p.y - off};
    }
    Ring ring;
    for (size_t i = 0; i < hull.size(); ++i) {
      ring.push_back(hull[i]);
      const Point2 &a = hull[i], &b = hull[(i + 1) % hull.size()];
      const int runs = *rc::gen::inRange(0, 4) == 0 ? *rc::gen::inRange(1, 3) : 0;
      for (int k = 1; k <= runs; ++k) {  // collinear run of straight vertices
        const Rational t = frac(k, runs + 1);
        ring.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      }
    }
    return make_polygon(ring, {});
  });
}

// B from A: −s·A + t (every edge of −B parallel to an edge of A, same direction), A itself, an axis
// rectangle (parallel to the axis edges A may have), or an independent convex polygon.
rc::Gen<Polygon> gen_partner(const Polygon& a) {
  return rc::gen::exec([a]() {
    const int mode = *rc::gen::inRange(0, 4);
    if (mode == 0) {
      const Rational s = *rc::gen::element(Rational(1), Rational(1, 2), Rational(3));
      const Point2 t{frac(*rc::gen::inRange(-4, 5), 3), frac(*rc::gen::inRange(-4, 5), 3)};
      Ring r;
      for (const Point2& p : a.outer) r.push_back({t.x - s * p.x, t.y - s * p.y});
      return make_polygon(r, {});
    }
    if (mode == 1) return a;
    if (mode == 2) {
      const Rational w = frac(*rc::gen::inRange(1, 9), 2), h = frac(*rc::gen::inRange(1, 9), 4);
      return make_polygon({{Rational(0), Rational(0)}, {w, Rational(0)}, {w, h}, {Rational(0), h}}, {});
    }
    return *gen_convex();
  });
}

}  // namespace

TEST_CASE("nfp convex fast path: unit square and a right triangle (hand-derived)", "[nfp][convex]") {
  // A = [0,1]² with a straight vertex at (1/2, 0); B = triangle (0,0),(1,0),(0,1), −B = (0,0),(−1,0),(0,−1).
  // A ⊕ (−B): y = −1 for x ∈ [0,1]; x = 1 up to y = 1; y = 1 back to x = −1; x = −1 down to y = 0;
  // then the diagonal back to (0,−1): the pentagon below, from its bottom-left vertex, CCW.
  const Polygon a = make_polygon({P(0, 0), P("1/2", "0"), P(1, 0), P(1, 1), P(0, 1)}, {});
  const Polygon b = make_polygon({P(0, 0), P(1, 0), P(0, 1)}, {});
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  CHECK(n.closure[0].holes.empty());
  CHECK(n.closure[0].outer == Ring{P(0, -1), P(1, -1), P(1, 1), P(-1, 1), P(-1, 0)});
  CHECK(n.crack_edges.empty());
  CHECK(n.crack_points.empty());
  detail::NfpStats st;
  detail::nfp_of_set({a}, b, &st);
  CHECK(st.segments == 0);  // the fast path ran: no convolution segment was built
  // a non-convex B takes the general path
  const Polygon l = make_polygon({P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)}, {});
  detail::NfpStats sl;
  detail::nfp_of_set({a}, l, &sl);
  CHECK(sl.segments > 0);
}

TEST_CASE("nfp convex fast path: two equal squares, parallel edges in both (hand-derived)", "[nfp][convex]") {
  const Polygon s = rect(0, 0, 2, 2);
  const Nfp n = nfp(s, s);
  REQUIRE(n.closure.size() == 1);
  CHECK(n.closure[0].outer == Ring{P(-2, -2), P(2, -2), P(2, 2), P(-2, 2)});
  CHECK(n.crack_edges.empty());
  CHECK(n.crack_points.empty());
}

TEST_CASE("nfp convex fast path equals CGAL's general path and the hull of vertex sums", "[property][nfp][convex]") {
  rc::prop("nfp(A,B) closure == canonical classify-all closure == hull{a - b}; no cracks", [] {
    const Polygon a = *gen_convex();
    const Polygon b = *gen_partner(a);
    detail::NfpStats st;
    const Nfp fast = detail::nfp_of_set({a}, b, &st);
    RC_ASSERT(st.segments == 0u);  // both convex: the fast path must have run
    RC_ASSERT(fast.crack_edges.empty() && fast.crack_points.empty());
    const Nfp n = nfp(a, b);
    const Nfp general = detail::nfp_of_set_classify_all({a}, b);
    const std::vector<Polygon> g = canonical(general.closure);
    RC_ASSERT(n.closure.size() == 1u);
    RC_ASSERT(g.size() == 1u);
    RC_ASSERT(n.closure[0].holes.empty() && g[0].holes.empty());
    RC_ASSERT(n.closure[0].outer == g[0].outer);
    RC_ASSERT(n.closure[0].outer == hull_of_sums(a, b)[0].outer);
    RC_ASSERT(general.crack_edges.empty());
    RC_ASSERT(general.crack_points.empty());
    RC_TAG(a.outer.size() + b.outer.size() > convex_hull(a.outer).size() + convex_hull(b.outer).size() ? "straight vertices"
                                                                                                        : "strict");
  });
}
