// packoracle/arrangement.hpp — exact cell classification of a segment arrangement (§1.4).
// Number model: exact rationals (CGAL Arrangement_2 over Epeck in src/geom2d/arrangement_cgal.cpp).
//
// The arrangement of `segments` splits the plane into open faces, open edges and vertices. When a
// set X is a union of such cells (true when every boundary and crack of X is among the segments),
// `member` — evaluated once per cell at an exact sample point (an interior point of a face, the
// midpoint of an edge, the vertex itself) — describes X exactly, INCLUDING its lower-dimensional
// parts. The result is the closed set as a Region: maximal faces (adjacent member faces merged,
// with holes), isolated member edges (merged when collinear and contiguous), isolated member points.
// Requires X closed (checked: a member face whose boundary edge is not a member throws internal).
#pragma once
#include <functional>
#include <vector>

#include "packoracle/region.hpp"

namespace packoracle {

struct ArrangementStats {
  size_t vertices = 0, edges = 0, faces = 0, member_calls = 0;
};

Region classify_arrangement(const std::vector<Segment2>& segments,
                            const std::function<bool(const Point2&)>& member,
                            ArrangementStats* stats = nullptr);

// All boundary edges of polygons, as segments (helper for building arrangements).
void append_boundary_segments(const Polygon& p, std::vector<Segment2>& out);

}  // namespace packoracle
