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
// A point strictly inside a simple ring (= packoracle::interior_point of the ring as a polygon).
Point2 interior_point(const Ring& ring);

}  // namespace packoracle::detail
