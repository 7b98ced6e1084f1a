// NFP properties (issue #2 "Tests"): for random polygons with and without holes and rational p —
// including p at closure vertices, on closure edges, on cracks — in_overlap_locus(nfp(A,B), p) ⟺
// interiors_overlap(A, B+p) (direct method) ⟺ intersection_area(A, B+p) > 0 (Booleans); and
// nfp == nfp_reference exactly (symmetric difference of closures empty, equal crack lists).
// Seed: RC_PARAMS set by CTest (tests/CMakeLists.txt); RapidCheck prints it on failure.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/nest2d/prop_nfp_gen.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

// Probe points: closure vertices, closure edge midpoints, crack endpoints/midpoints, crack points,
// and random points on a 1/4 grid over the closure's bounding box.
std::vector<Point2> probes(const Nfp& n) {
  std::vector<Point2> out;
  for (const Polygon& c : n.closure) {
    auto ring = [&](const Ring& r) {
      for (size_t i = 0; i < r.size(); ++i) {
        const Point2& a = r[i];
        const Point2& b = r[(i + 1) % r.size()];
        out.push_back(a);
        out.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
      }
    };
    ring(c.outer);
    for (const Ring& h : c.holes) ring(h);
  }
  for (const Segment2& s : n.crack_edges) {
    out.push_back(s.a);
    out.push_back(s.b);
    out.push_back({(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2});
  }
  for (const Point2& p : n.crack_points) out.push_back(p);
  return out;
}

}  // namespace

TEST_CASE("nfp: p in the overlap locus iff the interiors of A and B+p overlap", "[property][nfp]") {
  rc::prop("in_overlap_locus == interiors_overlap == (intersection_area > 0)", [] {
    const Polygon a = *gen_polygon(4);
    const Polygon b = *gen_polygon(4);
    RC_TAG(a.holes.empty() ? "A without hole" : "A with hole");
    RC_TAG(b.holes.empty() ? "B without hole" : "B with hole");
    const Nfp n = nfp(a, b);
    RC_TAG(n.crack_edges.empty() && n.crack_points.empty() ? "no cracks" : "cracks");
    std::vector<Point2> ps = probes(n);
    // random points on the 1/4 grid of the closure's box
    const Box2 bb = bounding_box(n.closure.at(0));
    const int w = static_cast<int>(Rational((bb.max.x - bb.min.x) * 4).get_d()), h = static_cast<int>(Rational((bb.max.y - bb.min.y) * 4).get_d());
    for (int k = 0; k < 12; ++k)
      ps.push_back({bb.min.x + frac(*rc::gen::inRange(0, w + 1), 4), bb.min.y + frac(*rc::gen::inRange(0, h + 1), 4)});
    // keep the check affordable: at most 40 probes, spread over the list
    const size_t step = ps.size() > 40 ? ps.size() / 40 + 1 : 1;
    for (size_t i = 0; i < ps.size(); i += step) {
      const Point2& p = ps[i];
      const Polygon moved = translated(b, p);
      const bool locus = in_overlap_locus(n, p);
      const bool direct = interiors_overlap(a, moved).has_value();
      const bool by_area = intersection_area(a, moved) > 0;
      RC_ASSERT(locus == direct);
      RC_ASSERT(direct == by_area);
    }
  });
}

TEST_CASE("nfp equals the arrangement reference exactly", "[property][nfp]") {
  rc::prop("nfp == nfp_reference", [] {
    const Polygon a = *gen_polygon(3);
    const Polygon b = *gen_polygon(3);
    const Nfp f = nfp(a, b);
    const Nfp r = nfp_reference(a, b);
    RC_TAG(f.crack_edges.empty() && f.crack_points.empty() ? "no cracks" : "cracks");
    RC_ASSERT(difference(f.closure, r.closure).empty());
    RC_ASSERT(difference(r.closure, f.closure).empty());
    RC_ASSERT(f.crack_edges.size() == r.crack_edges.size());
    for (size_t i = 0; i < f.crack_edges.size(); ++i) {
      RC_ASSERT(f.crack_edges[i].a == r.crack_edges[i].a);
      RC_ASSERT(f.crack_edges[i].b == r.crack_edges[i].b);
    }
    RC_ASSERT(f.crack_points == r.crack_points);
  });
}

TEST_CASE("nfp: exact-fit rectangles in orthogonal parts (many cracks)", "[property][nfp]") {
  rc::prop("in_overlap_locus == interiors_overlap and nfp == nfp_reference, B a w×h bar", [] {
    const Polygon a = *rc::gen::oneOf(gen_ortho(4), gen_comb(5));
    const int w = *rc::gen::inRange(1, 3), h = *rc::gen::inRange(1, 3);
    const Rational s = *rc::gen::element(Rational(1), Rational(1, 2));
    const Polygon b = make_polygon({{Rational(0), Rational(0)}, {w * s, Rational(0)}, {w * s, h * s}, {Rational(0), h * s}}, {});
    const Nfp n = nfp(a, b);
    RC_TAG(n.crack_edges.empty() ? "no crack edges" : "crack edges");
    RC_TAG(n.crack_points.empty() ? "no crack points" : "crack points");
    for (const Point2& p : probes(n)) RC_ASSERT(in_overlap_locus(n, p) == interiors_overlap(a, translated(b, p)).has_value());
    const Nfp r = nfp_reference(a, b);
    RC_ASSERT(difference(n.closure, r.closure).empty());
    RC_ASSERT(difference(r.closure, n.closure).empty());
    RC_ASSERT(n.crack_edges.size() == r.crack_edges.size());
    for (size_t i = 0; i < n.crack_edges.size(); ++i) {
      RC_ASSERT(n.crack_edges[i].a == r.crack_edges[i].a);
      RC_ASSERT(n.crack_edges[i].b == r.crack_edges[i].b);
    }
    RC_ASSERT(n.crack_points == r.crack_points);
  });
}

TEST_CASE("nfp of a set of fixed parts (corridors between parts) equals the reference", "[property][nfp]") {
  rc::prop("nfp_of_set == nfp_of_set_reference, two parts a gap of 0, 1/2 or 1 apart", [] {
    const Polygon a1 = *gen_ortho(3, false);
    const Polygon a2r = *gen_ortho(3, false);
    const Rational gap = *rc::gen::element(Rational(0), Rational(1, 2), Rational(1));
    const Box2 b1 = bounding_box(a1), b2 = bounding_box(a2r);
    const Polygon a2 = translated(a2r, {b1.max.x - b2.min.x + gap, Rational(*rc::gen::inRange(-1, 2))});
    const Polygon b = make_polygon({{Rational(0), Rational(0)}, {Rational(1, 2), Rational(0)}, {Rational(1, 2), Rational(1)}, {Rational(0), Rational(1)}}, {});
    const std::vector<Polygon> fixed{a1, a2};
    const Nfp n = detail::nfp_of_set(fixed, b);
    const Nfp r = detail::nfp_of_set_reference(fixed, b);
    RC_TAG(n.crack_edges.empty() && n.crack_points.empty() ? "no cracks" : "cracks");
    RC_ASSERT(difference(n.closure, r.closure).empty());
    RC_ASSERT(difference(r.closure, n.closure).empty());
    RC_ASSERT(n.crack_edges.size() == r.crack_edges.size());
    for (size_t i = 0; i < n.crack_edges.size(); ++i) {
      RC_ASSERT(n.crack_edges[i].a == r.crack_edges[i].a);
      RC_ASSERT(n.crack_edges[i].b == r.crack_edges[i].b);
    }
    RC_ASSERT(n.crack_points == r.crack_points);
    for (const Point2& p : probes(n)) {
      const Polygon moved = translated(b, p);
      RC_ASSERT(in_overlap_locus(n, p) == (interiors_overlap(a1, moved).has_value() || interiors_overlap(a2, moved).has_value()));
    }
  });
}
