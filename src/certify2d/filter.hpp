// Floating-point filter for the narrow phase of `certify` (issue #3, docs/certify2d.md §4).
// Number model: each exact vertex is held as its image in the one filtered kernel
// (src/core/filtered_kernel.hpp, docs/filtered_kernel.md: doubles with a proven error bound). A
// filter answer is returned only when every sign it used is certain; otherwise the caller runs the
// exact predicates.
#pragma once
#include <vector>

#include "packoracle/shape.hpp"
#include "src/core/filtered_kernel.hpp"

namespace packoracle::certify::detail {

using FBox = fk::FBox;  // outward-rounded: contains the exact box

struct FPoly {
  std::vector<fk::FPoint> v;                 // vertices of all rings, concatenated
  std::vector<std::pair<int, int>> edges;    // vertex index pairs (directed, interior on the left)
  std::vector<int> ring_start;               // first edge of each ring (outer ring first)
  FBox box;
};

FPoly make_fpoly(const Polygon& p);
// The FPoly of the item placed by k quarter turns then translated by t, from the item's FPoly
// (issue #12 goal B: no mpq → double conversion per placed vertex). A quarter turn of an image is
// exact (swap / negate); the translation is fk::translate (docs/filtered_kernel.md §5).
FPoly placed_fpoly(const FPoly& item, int k, const fk::FPoint& t);

enum class BoundaryRelation {
  disjoint,   // certain: no edge of A meets an edge of B (closed segments)
  crossing,   // certain: two edges cross transversally at a point interior to both
  unknown,    // some sign could not be certified: use exact predicates
};
BoundaryRelation boundary_relation(const FPoly& a, const FPoly& b);

// packoracle::locate(p, polygon) from images, for a point p known NOT to lie on the polygon's
// boundary (e.g. a vertex of A when boundary_relation(A, B) is disjoint): the same winding rule
// with every y-comparison and orientation sign certified by fk (docs/filtered_kernel.md §11).
// Returns 1 (inside), 0 (outside) or fk::kUnknown.
int locate_off_boundary(const fk::FPoint& p, const FPoly& poly);

}  // namespace packoracle::certify::detail
