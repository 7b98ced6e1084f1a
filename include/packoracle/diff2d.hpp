// packoracle/diff2d.hpp — a fast packer's NFP / IFP against the exact ones (issue #8, `diff`).
// Number model: exact rationals in and out. No CGAL types, no JSON (the writer is src/io/diff_json.cpp).
//
// Sets compared (docs/diff.md):
//   NFP: exact overlap locus O = int(closure) \ cracks (open, nest2d.hpp `Nfp`). The candidate
//        FORBIDS X = ∪ int(face_i) (Interpretation::open, default: boundary and outside allowed, as
//        regularized packers use an NFP) or X = ∪ face_i (Interpretation::closed: touching forbidden),
//        minus the candidate's own crack edges and points (allowed).
//        false_free = O \ X (allowed, overlapping), false_blocked = X \ O (forbidden, feasible).
//   IFP: exact I = ifp(S, B) (closed, with segments and points). The candidate ALLOWS
//        Y = ∪ face_i (closed, default) or ∪ int(face_i) (open), plus its edges and points.
//        false_free = Y \ I (allowed, B+p not inside S), false_blocked = I \ Y.
// Each difference is reported as the REGION of its CLOSURE (faces = the regularized 2D part, plus the
// lower-dimensional parts outside those faces, which a regularized symmetric difference hides), its
// exact area, and a witness point IN the set itself (not only in its closure), re-verified by the
// direct predicates (interiors_overlap / contains), never by the diff code.
#pragma once
#include <optional>
#include <vector>

#include "packoracle/nest2d.hpp"
#include "packoracle/region.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::diff2d {

// A fast packer's NFP or IFP: polygons (any orientation, holes; overlapping allowed) plus, if the
// packer has them, lower-dimensional parts (NFP: allowed cracks; IFP: allowed segments / points).
struct Candidate {
  std::vector<Polygon> faces;
  std::vector<Segment2> edges;
  std::vector<Point2> points;
};

enum class Interpretation { open, closed };

struct DiffPart {
  Region region;                  // closure of the set (canonical form)
  Rational area = 0;              // exact area (of the set and of its closure)
  std::optional<Point2> witness;  // a point of the set; nullopt iff the set is empty
  // Independent re-verification of the witness at the moving part's pose B + witness:
  //   NFP false_free / IFP false_blocked: the "positive" fact (overlap / containment) holds;
  //   overlap_point = an exact point strictly inside A ∩ (B+w) (NFP false_free) or a point of
  //   (B+w) \ S (IFP false_free); nullopt where the fact is a non-overlap / containment.
  std::optional<Point2> evidence;
};

struct DiffResult {
  bool equal = true;              // both parts empty
  DiffPart false_free, false_blocked;
  std::vector<Segment2> lost_edges;  // exact lower-dimensional placements (cracks / IFP segments) the
  std::vector<Point2> lost_points;   // candidate does not allow (subset of false_blocked's region)
  Interpretation interpretation = Interpretation::open;
};

// diff nfp: candidate NFP of FIXED A and MOVING B (reference point = B's origin) vs nfp(A, B).
DiffResult diff_nfp(const Polygon& fixed, const Polygon& moving, const Candidate& candidate,
                    Interpretation interp = Interpretation::open);
// The same with a precomputed exact NFP (must be nfp(fixed, moving)).
DiffResult diff_nfp(const Polygon& fixed, const Polygon& moving, const Nfp& exact, const Candidate& candidate,
                    Interpretation interp);
// diff ifp: candidate IFP of SHEET S and MOVING B vs ifp(S, B).
DiffResult diff_ifp(const Polygon& sheet, const Polygon& moving, const Candidate& candidate,
                    Interpretation interp = Interpretation::closed);
DiffResult diff_ifp(const Polygon& sheet, const Polygon& moving, const Region& exact, const Candidate& candidate,
                    Interpretation interp);

// The exact NFP / IFP as a candidate (for self-diffs and tests).
Candidate candidate_of(const Nfp& n);
Candidate candidate_of(const Region& r);

// `--against clipper1 --grid G` (src/nest2d/diff_clipper.cpp): Clipper1's integer NFP of A and B:
// every coordinate times G rounded to the nearest integer (ties away from zero, like Clipper's own
// Round), MinkowskiSum(−B_outer, rings of A, closed) ∪ (A + (−B)_0) ∪ ((−B) + A_0) under the
// non-zero rule (the seed's back-end), then scaled back by exactly 1/G. G > 0; the scaled
// coordinates must fit Clipper's range (|x·G| ≤ 4·10^18, else Error(invalid_argument)).
Candidate clipper1_nfp(const Polygon& fixed, const Polygon& moving, const Rational& grid);

// "Wrong beyond rounding" (ESICUP XML, docs/diff.md §4): a point of `region` (faces, edges or points)
// outside the CLOSED Chebyshev tol-neighbourhood N = ∪_s (s ⊕ [−tol, tol]²) of `segments` (the exact
// set's boundary and cracks); nullopt when region ⊆ N. Rounding each vertex of an exact polygon P
// by ≤ tol per coordinate moves every boundary point by ≤ tol (linear interpolation), so the
// symmetric difference with P lies in N (the winding number of a point outside N is unchanged
// along the straight-line homotopy): a point outside N is an error no such rounding explains.
std::optional<Point2> outside_neighbourhood(const Region& region, const std::vector<Segment2>& segments,
                                            const Rational& tol);

// `diff layout` (issue #8 item 4): replay a placement sequence. Part k is the placed polygon P_k;
// its moving shape is B_k = P_k − c_k and its position c_k = the lower corner of P_k's bounding box
// (the reference point). F_k = the exact closed feasible set of B_k on the sheet with obstacles
// P_0 .. P_{k−1} (the packer's own earlier placements, feasible_set, σ = 0).
struct LayoutStep {
  Point2 position;                       // c_k
  bool in_feasible = false;              // c_k ∈ F_k (closed)
  int position_dimension = -1;           // local dimension of F_k at c_k (2, 1, 0), -1 if not in F_k
  bool outside_sheet = false;            // P_k ⊄ sheet (outer ring or a hole violated)
  std::vector<size_t> overlaps;          // earlier parts j with int P_j ∩ int P_k ≠ ∅
  Rational overlap_area = 0;             // Σ_j area(P_j ∩ P_k) over those
  std::optional<Rational> distance2;     // squared distance from c_k to F_k when c_k ∉ F_k (nullopt: F_k = ∅)
  std::optional<Point2> bottom_left;     // p* of F_k
  int bottom_left_dimension = -1;        // dimension of the part of F_k p* lies in
  bool is_bottom_left = false;           // c_k == p*
  std::optional<Point2> displacement;    // c_k − p*
  Region feasible;                       // F_k (canonical), for pictures
};
struct LayoutDiff {
  std::vector<LayoutStep> steps;
  size_t steps_outside_f = 0, steps_not_bottom_left = 0;
  Rational sheet_area = 0, layout_area = 0;  // area(sheet), area(∪ P_k)
  // the exact rule replayed on the same sequence (same rotations): each B_k at the exact p* of its
  // F given the EXACT earlier placements; parts whose F is empty are skipped
  std::vector<std::optional<Point2>> exact_positions;
  Rational exact_placed_area = 0;            // area(∪ exact placements) (interior-disjoint: Σ)
};
LayoutDiff diff_layout(const Polygon& sheet, const std::vector<Polygon>& placed);

}  // namespace packoracle::diff2d
