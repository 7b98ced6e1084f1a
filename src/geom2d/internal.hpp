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
// base + t·v for t = 1/2, 1/4, ... until the point is strictly inside both polygons.
std::optional<Point2> nudge_inside_both(const Point2& base, const Rational& vx, const Rational& vy,
                                        const Polygon& a, const Polygon& b);
// A point strictly inside a simple ring.
Point2 interior_point(const Ring& ring);

}  // namespace packoracle::detail
