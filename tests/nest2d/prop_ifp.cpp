// IFP properties (issue #2 "Tests"): p ∈ ifp(S,B) ⟺ contains(S, B+p) (independent direct
// containment test), probing region vertices, edge midpoints, lower-dimensional parts and grid
// points; ifp_hull == ifp when S is convex (so ifp_hull ⊆ ifp for convex S and convex B).
// Seed: RC_PARAMS set by CTest (tests/CMakeLists.txt); RapidCheck prints it on failure.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cstdlib>
#include <iostream>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/nest2d/prop_nfp_gen.hpp"
#include "tests/nest2d/region_compare.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

Polygon scaled(const Polygon& p, const Rational& s) {
  Polygon q = p;
  for (Point2& v : q.outer) v = {v.x * s, v.y * s};
  for (Ring& h : q.holes)
    for (Point2& v : h) v = {v.x * s, v.y * s};
  return q;
}

Polygon hull_of(const Polygon& p) { return make_polygon(convex_hull(p.outer), {}); }

std::vector<Point2> probes(const Region& r) {
  std::vector<Point2> out;
  for (const Polygon& f : r.faces) {
    auto ring = [&](const Ring& g) {
      for (size_t i = 0; i < g.size(); ++i) {
        out.push_back(g[i]);
        const Point2& b = g[(i + 1) % g.size()];
        out.push_back({(g[i].x + b.x) / 2, (g[i].y + b.y) / 2});
      }
    };
    ring(f.outer);
    for (const Ring& h : f.holes) ring(h);
  }
  for (const Segment2& s : r.edges) {
    out.push_back(s.a);
    out.push_back(s.b);
    out.push_back({(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2});
    out.push_back({(3 * s.a.x + s.b.x) / 4, (3 * s.a.y + s.b.y) / 4});
  }
  for (const Point2& p : r.points) out.push_back(p);
  return out;
}


}  // namespace

TEST_CASE("ifp: p in the IFP iff B+p is contained in S", "[property][ifp]") {
  rc::prop("contains_point(ifp(S,B), p) == contains(S, B+p)", [] {
    const Polygon s = scaled(*gen_polygon(4), 2);
    const Polygon b = *gen_polygon(2);
    RC_TAG(s.holes.empty() ? "S without hole" : "S with hole");
    RC_TAG(b.holes.empty() ? "B without hole" : "B with hole");
    if (std::getenv("PACKORACLE_DEBUG_IFP")) std::cerr << "S=" << describe(s) << " B=" << describe(b) << std::endl;
    const Region r = ifp(s, b);
    RC_TAG(r.empty() ? "empty" : !r.edges.empty() || !r.points.empty() ? "lower-dimensional parts" : "faces only");
    std::vector<Point2> ps = probes(r);
    const Box2 sb = bounding_box(s), bb = bounding_box(b);
    const Point2 lo{sb.min.x - bb.min.x, sb.min.y - bb.min.y}, hi{sb.max.x - bb.max.x, sb.max.y - bb.max.y};
    if (lo.x <= hi.x && lo.y <= hi.y) {
      const int w = static_cast<int>(Rational((hi.x - lo.x) * 4).get_d()), h = static_cast<int>(Rational((hi.y - lo.y) * 4).get_d());
      for (int k = 0; k < 10; ++k)
        ps.push_back({lo.x + frac(*rc::gen::inRange(0, w + 1), 4), lo.y + frac(*rc::gen::inRange(0, h + 1), 4)});
    }
    const size_t step = ps.size() > 40 ? ps.size() / 40 + 1 : 1;
    for (size_t i = 0; i < ps.size(); i += step) RC_ASSERT(contains_point(r, ps[i]) == contains(s, translated(b, ps[i])));
  });
}

TEST_CASE("ifp: generic complement construction equals the rectangle fast path", "[property][ifp]") {
  rc::prop("ifp_generic(box, B) == ifp(box, B)", [] {
    const int w = *rc::gen::inRange(1, 6), h = *rc::gen::inRange(1, 6);
    const Polygon s = rect(0, 0, w, h);
    const Polygon b = *gen_polygon(2);
    const Region fast = ifp(s, b);
    RC_TAG(fast.empty() ? "empty" : fast.faces.empty() ? "lower-dimensional" : "face");
    RC_ASSERT(same_region(fast, detail::ifp_generic(s, b)));
  });
}

TEST_CASE("ifp_hull equals ifp when the sheet is convex", "[property][ifp]") {
  rc::prop("ifp_hull(S,B) == ifp(S,B) for convex S", [] {
    const Polygon s = hull_of(scaled(*gen_star(4, false), 2));
    const Polygon b = *gen_polygon(2);
    const Region h = ifp_hull(s, b), r = ifp(s, b);
    RC_TAG(r.empty() ? "empty" : "non-empty");
    RC_ASSERT(same_region(h, r));
  });
}

// classify_arrangement once overflowed the stack (CGAL landmark point location) on
// tests/fixtures/nest2d/ifp_hull_classify_crash.json; face samples no longer use point location.
TEST_CASE("ifp_hull equals its arrangement reference", "[property]") {
  rc::prop("ifp_hull == ifp_hull_reference", [] {
    const Polygon s = scaled(*gen_polygon(4), 2);
    const Polygon b = *gen_polygon(2);
    const Region h = ifp_hull(s, b);
    RC_TAG(h.empty() ? "empty" : !h.edges.empty() || !h.points.empty() ? "lower-dimensional parts" : "faces only");
    if (std::getenv("PACKORACLE_DEBUG_HULL")) std::cerr << "S=" << describe(s) << " B=" << describe(b) << std::endl;
    RC_ASSERT(same_region(h, detail::ifp_hull_reference(s, b)));
  });
}

