// packoracle/region.hpp — a closed planar set with its lower-dimensional parts (§1.3–1.4).
// Number model: exact rationals. A REGION is closed 2D faces (maximal: faces sharing an edge are
// merged), plus closed segments and points not contained in any face. Regularized Booleans drop
// the segments and points; packoracle keeps them because exact-fit placements live there.
#pragma once
#include <utility>
#include <vector>

#include "packoracle/shape.hpp"

namespace packoracle {

struct Segment2 {
  Point2 a, b;
};

struct Region {
  std::vector<Polygon> faces;     // validated polygons with holes, pairwise interior-disjoint
  std::vector<Segment2> edges;    // closed segments outside every face (touching allowed at ends)
  std::vector<Point2> points;     // isolated points outside every face and segment
  bool empty() const { return faces.empty() && edges.empty() && points.empty(); }
};

// Is p in the closed set described by the region?
bool contains_point(const Region& r, const Point2& p);
// Merges collinear closed segments that overlap or touch into maximal ones (degenerate segments
// dropped); each result has a <lex b, the list is sorted lexicographically (issue #14: one copy).
std::vector<Segment2> merge_collinear(std::vector<Segment2> segs);
// Canonical order (faces by bottom-left vertex, segments and points lexicographically), so that
// output is byte-identical for equal sets computed in different ways.
void canonicalize(Region& r);

}  // namespace packoracle
