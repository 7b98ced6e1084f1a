// Private helpers shared by the 2D translation units (not part of the public API).
#pragma once
#include <optional>
#include <vector>

#include "packoracle/predicates.hpp"

namespace packoracle::detail {

struct Edge {
  const Point2* a;
  const Point2* b;
};
// All directed edges of a polygon (outer then holes); interior on the left when validated.
std::vector<Edge> edges_of(const Polygon& p);
// The crossing point of two properly crossing segments.
Point2 proper_crossing_point(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1);
// A point strictly inside both polygons, exact and without iteration cap (issue #14 item 7), given
// a point `base` every neighbourhood of which meets int a ∩ int b; nullopt if that premise fails.
std::optional<Point2> witness_near(const Point2& base, const Polygon& a, const Polygon& b);
// x of the crossings of the line y = y0 with the edges of p (all rings), sorted; y0 must not be a
// vertex y, so every crossing is proper and int p ∩ {y = y0} = ∪_k (xs[2k], xs[2k+1]) (§1.1).
std::vector<Rational> crossings_at(const Polygon& p, const Rational& y0);
// The distinct vertex y-coordinates of p (all rings), ascending.
std::vector<Rational> vertex_ys(const Polygon& p);
// A point strictly inside a simple ring (= packoracle::interior_point of the ring as a polygon).
Point2 interior_point(const Ring& ring);
// The same closed set with every ring simple: a ring visiting a vertex twice is cut there into
// its loops; pinched outer loops become separate faces, holes go to the smallest outer loop
// around them (CGAL's Boolean output may pinch; the arrangement path never does).
std::vector<Polygon> split_pinched(const Polygon& p);

}  // namespace packoracle::detail
