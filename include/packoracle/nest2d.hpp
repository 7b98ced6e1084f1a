// packoracle/nest2d.hpp — the exact 2D kernels of §1.2–1.5: no-fit polygon, inner-fit polygon,
// closed feasible set with clearance, bottom-left point.
// Number model: exact rationals in and out (CGAL Epeck inside src/nest2d/*_cgal.cpp). Inputs are
// validated polygons (make_polygon): outer CCW, holes CW. Obstacles are given at their final position.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/region.hpp"
#include "packoracle/shape.hpp"

namespace packoracle {

// NFP(A,B) = A ⊕ (−B) (§1.2). `closure` is the regular closed set (polygons with holes); the overlap
// locus {p : int A ∩ int(B+p) ≠ ∅} is int(closure) minus the cracks: segments and points inside the
// closure where B+p only touches A (B sliding in a slot of exactly its width, B in a pocket of exactly
// its size).
struct Nfp {
  std::vector<Polygon> closure;
  std::vector<Segment2> crack_edges;
  std::vector<Point2> crack_points;
};
Nfp nfp(const Polygon& fixed, const Polygon& moving);

// Is p in the open overlap locus (int(closure) minus cracks)? Equals interiors_overlap(A, B+p).
bool in_overlap_locus(const Nfp& n, const Point2& p);

// IFP(S,B) = S ⊖ B = {p : B+p ⊆ S} (§1.3), exact erosion for non-convex S and B with holes, as a
// CLOSED set including its lower-dimensional parts (B exactly as wide as a corridor: a segment;
// B equal to S: a point).
Region ifp(const Polygon& sheet, const Polygon& moving);
// The convex-hull-vertex approximation fast packers use: ∩_{v ∈ vertices of hull(B)} (S − v).
// Exact for convex S (then equal to ifp); NOT a subset of ifp on concave sheets.
Region ifp_hull(const Polygon& sheet, const Polygon& moving);

// Feasible set F (§1.4): {p : B+p ⊆ S, int(B+p) ∩ int(O_i) = ∅ for all i, dist(B+p, O_i) ≥ σ and
// dist(B+p, ∂S) ≥ σ}. For σ = 0 it is exact; for σ > 0 it may be a conservative subset, flagged by
// exact = false (its vertices are still verified exactly). An empty answer for σ > 0 is either
// proven (exact = true) or undecided (decided = false; docs/feasible.md §4, issue #14 item 4).
struct FeasibleProblem {
  Polygon sheet;
  std::vector<Polygon> obstacles;
  Polygon moving;
  Rational clearance = 0;
};
struct FeasibleResult {
  Region feasible;
  std::optional<Point2> bottom_left;  // lexicographic argmin (y, then x) over F (§1.5)
  int dimension = -1;                 // 2, 1 or 0: the dimension of the part of F it lies in; -1 if F empty
  bool exact = true;
  // false only for σ > 0 when no placement was found and emptiness was not proven: then `feasible`
  // is empty and means "unknown", and undecided_reason says why (the CLI exits 4).
  bool decided = true;
  std::string undecided_reason;
};
FeasibleResult feasible_set(const FeasibleProblem& problem);

// §1.5: the lexicographic (y, then x) minimum of a closed polygonal set (attained at a vertex, an
// edge end or a point); nullopt when the region is empty. The one bottom-left primitive.
std::optional<Point2> bottom_left_point(const Region& region);

// Slow, independent exact reference implementations (full arrangement + direct overlap tests), used
// by the tests to prove the fast paths equal.
Nfp nfp_reference(const Polygon& fixed, const Polygon& moving);
FeasibleResult feasible_set_reference(const FeasibleProblem& problem);

}  // namespace packoracle
