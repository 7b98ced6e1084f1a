// packoracle/booleans.hpp — regularized Boolean operations on polygons with holes
// (CGAL General_polygon_set_2 over the exact Epeck kernel, in src/geom2d/booleans_cgal.cpp).
// Number model: exact rationals in and out. Results are REGULAR closed sets: lower-dimensional
// pieces (a shared edge, a touching point) are dropped by definition — the NFP / feasible-set code
// recovers those separately (§1.4). Result polygons have an outer ring CCW and holes CW, sorted
// canonically. Every ring is simple (visits each vertex once): two parts pinched at a vertex are
// two polygons; a hole may touch its outer ring or another hole at a vertex.
#pragma once
#include <vector>

#include "packoracle/shape.hpp"

namespace packoracle {

std::vector<Polygon> intersection(const Polygon& a, const Polygon& b);
std::vector<Polygon> union_of(const std::vector<Polygon>& parts);
std::vector<Polygon> difference(const std::vector<Polygon>& a, const std::vector<Polygon>& b);
// Exact area of A ∩ B (> 0 iff the interiors overlap).
Rational intersection_area(const Polygon& a, const Polygon& b);
// Exact area of the union (for utilization U = area(∪ parts) / area(sheet), §1.6).
Rational union_area(const std::vector<Polygon>& parts);
Rational total_area(const std::vector<Polygon>& parts);

}  // namespace packoracle
