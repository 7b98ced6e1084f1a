// Private helpers of the NFP / IFP kernels (src/nest2d/nfp*.cpp, ifp*.cpp); not public API.
// Number model: exact rationals. The CGAL parts live in nfp_cgal.cpp only.
#pragma once
#include <functional>
#include <vector>

#include "packoracle/nest2d.hpp"
#include "packoracle/region.hpp"

namespace packoracle::detail {

// ---- nfp_cgal.cpp (CGAL Epeck) -----------------------------------------------------------------
// Regular closed set ∪_i (fixed_i ⊕ m): CGAL reduced-convolution Minkowski sums (Behar & Lien),
// joined when there are several fixed polygons. Collinear vertices removed; outer CCW, holes CW.
std::vector<Polygon> minkowski_closure(const std::vector<Polygon>& fixed, const Polygon& m);
// Regularized union of polygons.
std::vector<Polygon> union_closure(const std::vector<Polygon>& polys);
// Regularized difference box \ ∪ polys.
std::vector<Polygon> box_minus(const Box2& box, const std::vector<Polygon>& polys);

// ---- nfp.cpp -------------------------------------------------------------------------------------
// Convolution segments of A ⊕ M (§1.2): edge of A + vertex of M and vertex of A + edge of M.
// reduced = true keeps only the pairs whose edge direction lies in the (closed) normal-cone range of
// a convex (or straight) vertex — the reduced convolution of Behar & Lien, which carries every
// non-overlapping contact translation; reduced = false returns ALL pairs (the reference).
void convolution_segments(const Polygon& a, const Polygon& m, bool reduced, std::vector<Segment2>& out);

// Statistics of one crack recovery (for docs / benchmarks).
struct NfpStats {
  size_t segments = 0, pieces = 0, inside_pieces = 0, overlap_tests = 0, candidate_points = 0, full_tests = 0;
  double t_closure = 0, t_segments = 0, t_cuts = 0, t_classify = 0;  // seconds, when stats are asked for
};

// NFP of a set of interior-disjoint fixed polygons against one moving polygon: the closure and the
// cracks of O = ∪_i O(fixed_i, moving). The fast path of nfp() and of ifp().
Nfp nfp_of_set(const std::vector<Polygon>& fixed, const Polygon& moving, NfpStats* stats = nullptr,
               const Box2* clip = nullptr);
// The same with the crack recovery of unoriented input: every candidate piece and cut point classified
// (the state before issue #12; for the tests and bench_nfp_scaling).
Nfp nfp_of_set_classify_all(const std::vector<Polygon>& fixed, const Polygon& moving, NfpStats* stats = nullptr);
// The crack recovery of nfp_of_set, for any open set O with closure `out.closure`: `raw` must
// contain ∂O and every crack, lie in the closure, and in_open_set(p) decide p ∈ O. Fills
// out.crack_edges / out.crack_points (docs/nfp_ifp.md §2).
// With `clip`, only cracks meeting that closed box are wanted: segments missing it are dropped
// (every cut of a piece inside the box comes from a segment that meets the box).
void recover_cracks(Nfp& out, std::vector<Segment2> raw, const std::function<bool(const Point2&)>& in_open_set,
                    NfpStats* stats = nullptr, const Box2* clip = nullptr);
// Reference: arrangement of ALL convolution segments, cells classified by the direct test.
Nfp nfp_of_set_reference(const std::vector<Polygon>& fixed, const Polygon& moving);

// Direct test: does int(fixed_i) ∩ int(moving + p) ≠ ∅ for some i?
bool overlaps_any(const std::vector<Polygon>& fixed, const Polygon& moving, const Point2& p);

// Merges collinear overlapping / contiguous closed segments into maximal ones, drops points that lie
// on a segment, and sorts both canonically (so two crack descriptions can be compared with ==).
void normalize_cracks(std::vector<Segment2>& edges, std::vector<Point2>& points);

// Removes consecutive collinear vertices of the rings of p (the point set is unchanged); a vertex
// occurring more than once in p (a pinch of CGAL's relatively simple rings) is kept.
void drop_collinear(Polygon& p);

// ---- ifp.cpp -------------------------------------------------------------------------------------
// The generic complement construction of ifp() (no rectangle fast path), exposed for the tests.
Region ifp_generic(const Polygon& sheet, const Polygon& moving);
// ifp_hull by the arrangement of all boundaries of S − v (classify_arrangement), for the tests.
Region ifp_hull_reference(const Polygon& sheet, const Polygon& moving);

}  // namespace packoracle::detail
