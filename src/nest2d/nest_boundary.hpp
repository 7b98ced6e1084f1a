// Boundary mode of the exact nester (§1.6 of the seed's math; issue #8; docs/nest.md §9): the
// rim-contact length c(p) of a candidate placement, the occupied arc intervals O of the rim, the
// score c(p) − 2|A(p) ∩ O| and the κ·min(per(B), P) acceptance test. Not public API.
// Number model: rim arcs are exact rational parameter intervals of the rim edges; every length is a
// sum Σ aᵢ·√rᵢ (aᵢ, rᵢ rational, rᵢ = a squared edge length), compared exactly (SqrtSum::sign:
// rational fast path, else CGAL CORE::Expr in sqrt_sum_cgal.cpp). No float decides anything.
#pragma once
#include <map>
#include <utility>
#include <vector>

#include "packoracle/region.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::nest::detail {

// Σ coef·√radicand over distinct radicands (radicand ≥ 0).
struct SqrtSum {
  std::map<Rational, Rational> terms;  // radicand -> coefficient
  void add(const Rational& coef, const Rational& radicand);
  SqrtSum& operator+=(const SqrtSum& o);
  SqrtSum scaled(const Rational& k) const;
  // exact sign (−1, 0, 1)
  int sign() const;
};
SqrtSum operator-(const SqrtSum& a, const SqrtSum& b);
// exact sign of Σ aᵢ√rᵢ by CGAL CORE::Expr (sqrt_sum_cgal.cpp); rᵢ ≥ 0
int sign_sqrt_sum_core(const std::vector<std::pair<Rational, Rational>>& coef_radicand);

// Closed parameter intervals [s, t] ⊂ [0, 1] (s < t) on one rim edge, sorted and disjoint.
using Intervals = std::vector<std::pair<Rational, Rational>>;
Intervals union_of(Intervals v);
Rational measure(const Intervals& v);
Rational measure_of_intersection(const Intervals& a, const Intervals& b);  // both normalized

// The rim: the boundary of the placement region (every ring), as directed edges, and the contact
// tolerance τ ≥ 0 (--tolerance; docs/nest.md §9).
struct Rim {
  std::vector<Segment2> edges;
  std::vector<Rational> len2;  // squared lengths
  Rational tol = 0, tol2 = 0;  // τ, τ²
};
Rim make_rim(const Polygon& region, const Rational& tolerance = 0);
// The exact perimeter of a rim / of a polygon (every ring).
SqrtSum rim_length(const Rim& rim);
SqrtSum perimeter(const Polygon& p);

// Per rim edge e: the parameter intervals where ∂placed runs along e with positive length. An edge
// f of `placed` is in contact when both its ends q lie within τ of the line through e, exactly
// cross(e, q − e.a)² ≤ τ²·|e|²; its interval is f projected onto e, u = dot(q − e.a, e)/|e|²,
// clipped to [0, 1]. τ = 0: collinear overlap (point touches have length 0).
std::vector<Intervals> rim_contact(const Rim& rim, const Polygon& placed);
// Σₑ measure(intervalsₑ)·|e|.
SqrtSum arc_length(const Rim& rim, const std::vector<Intervals>& per_edge);

struct Occupancy {
  std::vector<Intervals> per_edge;  // O, normalized
};
struct BoundaryScore {
  SqrtSum contact;  // c(p)
  SqrtSum score;    // c(p) − 2|A(p) ∩ O|
};
BoundaryScore boundary_score(const Rim& rim, const Occupancy& occ, const std::vector<Intervals>& contact);
void occupy(Occupancy& occ, const std::vector<Intervals>& contact);
// Every rim edge fully occupied (the rim-full early-out).
bool rim_full(const Rim& rim, const Occupancy& occ);
// The acceptance test: c ≥ κ·min(per(B), P) ⟺ c ≥ κ·per(B) or c ≥ κ·P.
bool accepted(const SqrtSum& contact, const Rational& kappa, const SqrtSum& part_perimeter, const SqrtSum& rim_perimeter);

}  // namespace packoracle::nest::detail
