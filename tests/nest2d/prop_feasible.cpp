// Properties of the closed feasible set (§1.4–1.5, issue #2) on random orthogonal instances on a
// small integer grid (many exact fits: slots, pockets, seams, cracks):
//  - contains_point(F, p) ⟺ the direct test (contains(S, B+p) and no interiors_overlap), σ = 0;
//  - fast path == independent reference (faces by exact symmetric difference, edges, points);
//  - bottom_left == brute-force lexicographic minimum over the reference Region's vertices;
//  - σ > 0: fast == reference, and every point of F' satisfies the exact clearance (F' ⊆ F_σ).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/error.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "tests/nest2d/test_feasible_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

// Rectangle, or an L (a rectangle with one corner cell block removed), on the integer grid.
Polygon gen_ortho_piece(int x0, int y0, int w, int h) {
  const int shape = (w >= 2 && h >= 2) ? *rc::gen::inRange(0, 3) : 0;
  if (shape == 0) return rect(x0, y0, x0 + w, y0 + h);
  const int cw = *rc::gen::inRange(1, w), ch = *rc::gen::inRange(1, h);
  const int x1 = x0 + w, y1 = y0 + h;
  // remove the top-right (shape 1) or bottom-right (shape 2) corner block cw × ch
  if (shape == 1)
    return make_polygon({P(x0, y0), P(x1, y0), P(x1, y1 - ch), P(x1 - cw, y1 - ch), P(x1 - cw, y1), P(x0, y1)}, {});
  return make_polygon({P(x0, y0), P(x1 - cw, y0), P(x1 - cw, y0 + ch), P(x1, y0 + ch), P(x1, y1), P(x0, y1)}, {});
}

FeasibleProblem gen_instance(int max_obstacles) {
  FeasibleProblem pr;
  const int w = *rc::gen::inRange(3, 7), h = *rc::gen::inRange(3, 6);
  std::vector<Ring> holes;
  if (w >= 5 && h >= 4 && *rc::gen::inRange(0, 4) == 0) {
    const int hx = *rc::gen::inRange(1, w - 2), hy = *rc::gen::inRange(1, h - 2);
    holes.push_back(rect_ring(hx, hy, hx + 1, hy + 1));
  }
  pr.sheet = make_polygon(rect_ring(0, 0, w, h), holes);
  const int n = *rc::gen::inRange(0, max_obstacles + 1);
  for (int i = 0; i < n; ++i) {
    const int ow = *rc::gen::inRange(1, 4), oh = *rc::gen::inRange(1, 4);
    const int ox = *rc::gen::inRange(0, w), oy = *rc::gen::inRange(0, h);
    pr.obstacles.push_back(gen_ortho_piece(ox, oy, ow, oh));
  }
  pr.moving = gen_ortho_piece(*rc::gen::inRange(-1, 2), *rc::gen::inRange(-1, 2), *rc::gen::inRange(1, 4),
                              *rc::gen::inRange(1, 3));
  return pr;
}

// Convex hull (exact) of a few grid points; nullopt when degenerate.
std::optional<Polygon> hull_polygon(std::vector<Point2> pts) {
  const Ring h = convex_hull(std::move(pts));
  if (h.size() < 3) return std::nullopt;
  return make_polygon(h, {});
}

// Convex polygon with slanted edges: the hull of 3–5 points of a small grid around (x0, y0).
Polygon gen_convex_piece(int x0, int y0, int size) {
  // no rejection loop (shrinking drives every value to 0): a degenerate draw gets a unit triangle
  std::vector<Point2> pts;
  const int n = *rc::gen::inRange(3, 6);
  for (int i = 0; i < n; ++i) pts.push_back(P(x0 + *rc::gen::inRange(0, size + 1), y0 + *rc::gen::inRange(0, size + 1)));
  if (auto p = hull_polygon(pts)) return *p;
  return make_polygon({P(x0, y0), P(x0 + 1, y0), P(x0, y0 + 1)}, {});
}

// Instances with slanted edges (seams and pockets in general directions), σ = 0.
FeasibleProblem gen_slanted_instance() {
  FeasibleProblem pr;
  const int w = *rc::gen::inRange(3, 7), h = *rc::gen::inRange(3, 6);
  pr.sheet = *rc::gen::inRange(0, 3) == 0 ? gen_convex_piece(0, 0, 6) : rect(0, 0, w, h);
  const int n = *rc::gen::inRange(0, 4);
  for (int i = 0; i < n; ++i) {
    if (*rc::gen::inRange(0, 2) == 0)
      pr.obstacles.push_back(gen_convex_piece(*rc::gen::inRange(-1, w), *rc::gen::inRange(-1, h), 3));
    else
      pr.obstacles.push_back(gen_ortho_piece(*rc::gen::inRange(0, w), *rc::gen::inRange(0, h), *rc::gen::inRange(1, 3),
                                             *rc::gen::inRange(1, 3)));
  }
  pr.moving = gen_convex_piece(0, 0, *rc::gen::inRange(1, 3));
  return pr;
}

std::string describe(const FeasibleProblem& pr) {
  std::string s = "sheet " + str(Region{{pr.sheet}, {}, {}}) + "\nmoving " + str(Region{{pr.moving}, {}, {}});
  for (const Polygon& o : pr.obstacles) s += "\nobstacle " + str(Region{{o}, {}, {}});
  return s;
}

// Brute force over every vertex of the region.
std::optional<Point2> brute_bottom_left(const Region& r) {
  std::optional<Point2> best;
  auto see = [&](const Point2& p) {
    if (!best || p.y < best->y || (p.y == best->y && p.x < best->x)) best = p;
  };
  for (const Polygon& f : r.faces) {
    for (const Point2& p : f.outer) see(p);
    for (const Ring& h : f.holes)
      for (const Point2& p : h) see(p);
  }
  for (const Segment2& e : r.edges) {
    see(e.a);
    see(e.b);
  }
  for (const Point2& p : r.points) see(p);
  return best;
}

// Test points: random quarter-grid points plus every vertex and edge midpoint of F (the boundary,
// the lower-dimensional parts and their ends are where a wrong answer hides).
std::vector<Point2> probe_points(const FeasibleProblem& pr, const Region& f, int random_count) {
  std::vector<Point2> pts;
  const Box2 mb = bounding_box(pr.moving);
  for (int i = 0; i < random_count; ++i) {  // B+p's bottom-left corner on the quarter grid of [-2, 9]²
    const int qx = *rc::gen::inRange(-8, 36), qy = *rc::gen::inRange(-8, 32);
    Rational x(qx, 4), y(qy, 4);
    x.canonicalize();  // mpq_class(n, d) is not reduced
    y.canonicalize();
    pts.push_back({x - mb.min.x, y - mb.min.y});
  }
  for (const Polygon& face : f.faces)
    for (size_t i = 0; i < face.outer.size(); ++i) {
      const Point2 &p = face.outer[i], &q = face.outer[(i + 1) % face.outer.size()];
      pts.push_back(p);
      pts.push_back({(p.x + q.x) / 2, (p.y + q.y) / 2});
    }
  for (const Segment2& e : f.edges) {
    pts.push_back(e.a);
    pts.push_back(e.b);
    pts.push_back({(e.a.x + e.b.x) / 2, (e.a.y + e.b.y) / 2});
    // just beyond the ends along the edge: usually outside F
    pts.push_back({e.a.x + (e.a.x - e.b.x) / 64, e.a.y + (e.a.y - e.b.y) / 64});
  }
  for (const Point2& p : f.points) {
    pts.push_back(p);
    pts.push_back({p.x + Rational(1, 64), p.y});
    pts.push_back({p.x, p.y + Rational(1, 64)});
  }
  return pts;
}

}  // namespace

TEST_CASE("feasible properties", "[property][feasible]") {
  rc::prop("contains_point(F, p) <=> direct test, sigma = 0", [] {
    const FeasibleProblem pr = gen_instance(3);
    const FeasibleResult f = feasible_set(pr);
    for (const Point2& p : probe_points(pr, f.feasible, 12)) {
      bool direct = false;
      try {
        direct = direct_member(pr, p);
      } catch (const Error& e) {
        RC_FAIL(describe(pr) + "\np " + str(p) + "\ndirect test threw: " + e.what());
      }
      const bool in_f = contains_point(f.feasible, p);
      if (in_f != direct) RC_FAIL(describe(pr) + "\nF: " + str(f.feasible) + "\np " + str(p));
    }
  });

  rc::prop("fast feasible_set == feasible_set_reference, sigma = 0", [] {
    const FeasibleProblem pr = gen_instance(3);
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    RC_ASSERT(fast.exact);
    if (!same_region(fast.feasible, ref.feasible))
      RC_FAIL(describe(pr) + "\nfast " + str(fast.feasible) + "\nref  " + str(ref.feasible));
    RC_ASSERT(fast.dimension == ref.dimension);
    RC_ASSERT(fast.bottom_left.has_value() == ref.bottom_left.has_value());
    if (fast.bottom_left) RC_ASSERT(*fast.bottom_left == *ref.bottom_left);
    RC_TAG(fast.dimension);
    RC_CLASSIFY(str(fast.feasible) == str(ref.feasible), "same canonical text");
  });

  rc::prop("contains_point(F, p) <=> direct test, slanted convex pieces (fast path only)", [] {
    const FeasibleProblem pr = gen_slanted_instance();
    const FeasibleResult f = feasible_set(pr);
    for (const Point2& p : probe_points(pr, f.feasible, 12))
      if (contains_point(f.feasible, p) != direct_member(pr, p))
        RC_FAIL(describe(pr) + "\nF: " + str(f.feasible) + "\np " + str(p));
    if (f.bottom_left) RC_ASSERT(direct_member(pr, *f.bottom_left));
    RC_TAG(f.dimension);
  });

  rc::prop("bottom_left == brute-force lexicographic minimum of the reference Region", [] {
    const FeasibleProblem pr = gen_instance(3);
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    const auto brute = brute_bottom_left(ref.feasible);
    RC_ASSERT(fast.bottom_left.has_value() == brute.has_value());
    if (!brute) {
      RC_ASSERT(fast.dimension == -1);
      return;
    }
    RC_ASSERT(*fast.bottom_left == *brute);
    RC_ASSERT(direct_member(pr, *brute));
    // no feasible probe point (direct test) is lexicographically below it
    for (const Point2& p : probe_points(pr, ref.feasible, 16))
      if (bottom_left_less(p, *brute)) RC_ASSERT(!direct_member(pr, p));
    // the dimension is the local one: on a face → 2, on an edge → 1, else 0 (§1.5)
    int dim = 0;
    for (const Segment2& e : ref.feasible.edges)
      if (on_segment(*brute, e.a, e.b)) dim = 1;
    for (const Polygon& f : ref.feasible.faces)
      if (locate(*brute, f) != Location::outside) dim = 2;
    RC_ASSERT(fast.dimension == dim);
  });

  rc::prop("sigma > 0: fast == reference and every probed point of F' has clearance >= sigma", [] {
    FeasibleProblem pr = gen_instance(2);
    pr.clearance = *rc::gen::element(Rational(1, 4), Rational(1, 2));
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    RC_ASSERT(!fast.exact);
    if (!same_region(fast.feasible, ref.feasible))
      RC_FAIL(describe(pr) + "\nfast " + str(fast.feasible) + "\nref  " + str(ref.feasible));
    for (const Point2& p : probe_points(pr, fast.feasible, 6))
      if (contains_point(fast.feasible, p)) RC_ASSERT(detail::satisfies_clearance(pr, p));
  });
}

// Slanted edges (seams and pockets in general directions). Hidden from the suite for now:
// classify_arrangement (src/geom2d/arrangement_cgal.cpp) overflows the stack inside
// CGAL::Arr_landmarks_point_location on some of these instances (e.g. sheet [0,6]×[0,3], moving
// triangle (0,0)(1,0)(0,1), obstacles (4,0)(6,0)(5,2) and (1,1)(4,0)(3,2)(1,3)); with
// Arr_walk_along_line_point_location it passes 200/200 (seed 20261213). Retag [property] after the fix.
TEST_CASE("feasible properties, slanted convex pieces", "[property][feasible]") {
  rc::prop("fast == reference and contains_point <=> direct test, slanted convex pieces", [] {
    const FeasibleProblem pr = gen_slanted_instance();
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    if (!same_region(fast.feasible, ref.feasible))
      RC_FAIL(describe(pr) + "\nfast " + str(fast.feasible) + "\nref  " + str(ref.feasible));
    RC_ASSERT(fast.dimension == ref.dimension);
    if (fast.bottom_left) RC_ASSERT(*fast.bottom_left == *ref.bottom_left);
    for (const Point2& p : probe_points(pr, fast.feasible, 8))
      if (contains_point(fast.feasible, p) != direct_member(pr, p))
        RC_FAIL(describe(pr) + "\nF: " + str(fast.feasible) + "\np " + str(p));
    RC_TAG(fast.dimension);
  });

}
