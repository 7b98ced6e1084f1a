// Bottom-left point of the closed feasible set (§1.5): the lexicographic (y, then x) minimum of F.
// F is a finite union of closed polygons, segments and points, and the lexicographic minimum of a
// polygon is attained at a vertex (lemma in proofs/), so the minimum over the faces' vertices, the
// edges' endpoints and the points is the minimum over F.
#include "packoracle/predicates.hpp"
#include "src/nest2d/feasible_internal.hpp"

namespace packoracle {

std::optional<Point2> bottom_left_point(const Region& f) {
  std::optional<Point2> best;
  auto consider = [&](const Point2& p) {
    if (!best || bottom_left_less(p, *best)) best = p;
  };
  for (const Polygon& face : f.faces) {
    for (const Point2& v : face.outer) consider(v);
    for (const Ring& h : face.holes)
      for (const Point2& v : h) consider(v);
  }
  for (const Segment2& e : f.edges) {
    consider(e.a);
    consider(e.b);
  }
  for (const Point2& p : f.points) consider(p);
  return best;
}

namespace detail {

void assign_bottom_left(FeasibleResult& result) {
  const Region& f = result.feasible;
  const std::optional<Point2> best = bottom_left_point(f);
  result.bottom_left = best;
  result.dimension = -1;
  if (!best) return;
  // the dimension of the part of F the point lies in: face, else isolated edge, else point
  for (const Polygon& face : f.faces)
    if (locate(*best, face) != Location::outside) {
      result.dimension = 2;
      return;
    }
  for (const Segment2& e : f.edges)
    if (on_segment(*best, e.a, e.b)) {
      result.dimension = 1;
      return;
    }
  result.dimension = 0;
}

}  // namespace detail

}  // namespace packoracle
