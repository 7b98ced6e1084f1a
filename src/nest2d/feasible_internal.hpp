// Private helpers of the feasible-set code (§1.4–1.5); not part of the public API. The benchmark
// runner includes this header (as "src/nest2d/feasible_internal.hpp") for the regularized peer.
// Number model: exact rationals (no CGAL types here).
#pragma once
#include <functional>
#include <vector>

#include "packoracle/nest2d.hpp"

namespace packoracle::detail {

// The purely regularized peer (what fast packers do): IFP faces minus the union of the NFP
// closures, with every lower-dimensional part dropped. Its region is a SUBSET of F; the
// bottom-left point is taken over that subset (so it can miss exact-fit placements, issue #2).
FeasibleResult feasible_set_regularized(const FeasibleProblem& problem);

// The two halves of one σ = 0 step, so that a nester (or the benchmark) can cache the NFPs:
// relevant_nfps = nfp(O_i, M) for the obstacles whose overlap locus can meet A (bbox test);
// feasible_combine = F from A = ifp(S, M) and those NFPs (lower_dim = false: the regularized peer).
std::vector<Nfp> relevant_nfps(const Region& a, const std::vector<Polygon>& obstacles, const Polygon& m);
Region feasible_combine(const Region& a, const std::vector<Nfp>& nfps, bool lower_dim);

// Counters of the last fast-path call on this thread (for the benchmark and the docs).
struct FeasibleStats {
  size_t obstacles_used = 0;       // obstacles whose NFP can meet the IFP (bbox test)
  size_t boundary_segments = 0;    // closure, crack and IFP segments inside the IFP box
  size_t candidate_segments = 0;   // segments that may carry lower-dimensional parts
  size_t candidate_points = 0;     // points tested as isolated parts
  size_t member_calls = 0;
  // wall-clock milliseconds of the phases of feasible_combine (informational)
  double ms_difference = 0, ms_segments = 0, ms_sweep = 0, ms_split = 0, ms_points = 0, ms_finish = 0;
};
const FeasibleStats& last_feasible_stats();

// σ > 0 (§1.4, conservative): P = the octagon {|x| ≤ σ, |y| ≤ σ, |x|+|y| ≤ c}, c = σ·1414214/10^6,
// which contains the closed disk of radius σ because c² ≥ 2σ² (1414214² = 2000001237796 > 2·10^12).
Rational octagon_c(const Rational& sigma);
Polygon clearance_octagon(const Rational& sigma);
// B ⊕ P by an independent construction: B ∪ ⋃_edges hull(e ⊕ P) (used by the reference).
Polygon grown_by_octagon_reference(const Polygon& moving, const Rational& sigma);

// σ > 0 when the octagon's F' is empty (issue #14 item 4, docs/feasible.md §4): levels 1..3 of
// rational unit directions u (the axes, ±u of every input edge normal that is a rational point of
// the unit circle, and the first-octant points ((1−t²), 2t)/(1+t²) of a t-grid plus a close
// convergent of tan 22.5°, mirrored into all octants), sorted by angle, deduplicated.
std::vector<Point2> clearance_directions(const FeasibleProblem& problem, int level);
// {x : u·x ≤ σ ∀u} ⊇ disk(σ) (tangent at σu) and hull{σu} ⊆ disk(σ); both centrally symmetric.
Polygon circumscribed_polygon(const std::vector<Point2>& dirs, const Rational& sigma);
Polygon inscribed_polygon(const std::vector<Point2>& dirs, const Rational& sigma);
// B ⊕ P (P convex, centrally symmetric, ∋ 0) by the independent construction of the reference.
Polygon grown_by_polygon_reference(const Polygon& moving, const Polygon& p);
// The σ > 0 driver shared by both paths. core(G) = the exact σ = 0 feasible set of the moving part
// G; grow(B, P) = B ⊕ P. F' = core(B ⊕ octagon); if empty, each level tries F_out = core(B ⊕ P_out)
// ⊆ F_σ (non-empty: the answer, exact = false), F_in = core(B ⊕ P_in) ⊇ F_σ (empty: F_σ = ∅
// proven, exact = true) and the vertices of F_in checked by satisfies_clearance (one that passes:
// F = {it}); after the last level the answer is undecided (decided = false).
FeasibleResult clearance_feasible(const FeasibleProblem& problem, const std::function<Region(const Polygon&)>& core,
                                  const std::function<Polygon(const Polygon&, const Polygon&)>& grow);

// Exact check of the σ-constraints at one translation: B+v ⊆ S, dist²(B+v, ∂S) ≥ σ² and
// clearance2(B+v, O_i) ≥ σ² for every obstacle. Used on every output vertex when σ > 0.
bool satisfies_clearance(const FeasibleProblem& problem, const Point2& v);
// Throws Error(internal) naming the first output vertex that fails satisfies_clearance.
void verify_clearance_vertices(const FeasibleProblem& problem, const Region& region);

// Canonical form of a region (both paths use it, so equal sets give equal output): collinear
// overlapping or contiguous edges merged into maximal segments, points on a face or an edge
// dropped, then canonicalize().
void finish_region(Region& region);

// §1.5: bottom-left = lexicographic (y, then x) minimum over the faces' vertices, the edges'
// endpoints and the points (the lexicographic minimum of a polygon is attained at a vertex);
// dimension = 2 if it lies on a face, else 1 if on an edge, else 0; -1 and no point if F = ∅.
void assign_bottom_left(FeasibleResult& result);

}  // namespace packoracle::detail
