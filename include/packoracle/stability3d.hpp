// packoracle/stability3d.hpp — the exact rigid-block equilibrium verdict of a pile (§2.7, issue #10;
// docs/stability.md).
// Number model: exact rationals. Contacts as in settle3d.hpp; masses = exact mesh volume × density;
// centres of mass exact. Friction pyramids have rational generators, proved inscribed in /
// circumscribed about the Coulomb cone |f_t| ≤ μ f_n by exact inequalities. The LP is solved by
// QSopt_ex (exact); its λ and Farkas vectors are re-verified here in exact rationals.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/settle3d.hpp"
#include "packoracle/shape.hpp"

namespace packoracle {

enum class StabilityVerdict { admissible, not_admissible, undecided };
const char* to_string(StabilityVerdict v);

struct StabilityOptions {
  Rational friction = 0;                 // μ ≥ 0
  Rational density = 1;                  // mass = density × exact volume (gravity g = 1 along −z)
  std::vector<std::string> fixed;        // ids of fixed stones (floor and walls are always fixed)
  unsigned facets = 8;                   // pyramid generators per contact point (even, ≥ 4)
  double time_limit_seconds = 0;         // per LP (0 = none); a limit gives undecided
};

struct StoneBalance {
  std::string id;
  bool fixed = false;
  Rational mass;
  Point3 com;
  // §2.7 gate: the xy projection of the COM in the convex hull of the support contact points (those
  // whose normal into the stone has a positive z component), exact.
  std::size_t support_points = 0;
  bool com_over_support = false;
  Ring support_hull;                         // CCW (1 or 2 points when degenerate)
  std::optional<std::pair<Point2, Point2>> witness_edge;  // COM strictly right of this hull edge
};

struct PyramidLp {
  bool solved = false;           // false: solver limit
  bool feasible = false;
  bool verified = false;         // the certificate passed the exact re-check
  Rational objective;            // Σ slack at the optimum
  std::vector<Rational> lambda;  // feasible: generator weights
  std::vector<Rational> farkas;  // infeasible: one value per equation row
  double seconds = 0;
};

// Per-stone verdict (issue #10 "verdict per pile and per stone"; docs/stability.md §per-stone): the
// stone's LOCAL equilibrium, every other stone held fixed (its own 6 rows, the generators of the
// contacts it is part of). A pile force set restricted to one stone solves its local LP, and a local
// Farkas vector padded with zeros is a pile Farkas vector: local NOT_ADMISSIBLE => pile NOT_ADMISSIBLE,
// pile ADMISSIBLE => every stone ADMISSIBLE (then the pile's forces are the certificate, no local LP).
struct LocalForce {
  std::size_t contact = 0, point = 0;  // contacts[contact].points[point]
  Point3 force;                        // exact force ON THIS STONE there
};
struct StoneVerdict {
  StabilityVerdict verdict = StabilityVerdict::undecided;
  bool from_pile = false;              // admissible because the pile is (certificate: the pile's forces)
  std::size_t columns = 0;             // unknowns of the local LP (0 when from_pile or no contact)
  std::vector<LocalForce> forces;      // local ADMISSIBLE: balance this stone alone, inscribed pyramids
  std::vector<Rational> farkas;        // local NOT_ADMISSIBLE: (v, ω) about the COM, circumscribed
  std::string reason;                  // undecided: why (between the pyramids, LP limit)
};

struct StabilityReport {
  StabilityVerdict verdict = StabilityVerdict::undecided;
  std::string reason;
  std::vector<StoneBalance> stones;
  std::vector<Contact> contacts;
  std::vector<std::size_t> free_stones;   // equation rows 6k..6k+5 belong to free_stones[k]
  std::size_t rows = 0, columns = 0;      // of the equilibrium system A λ = b (without slacks)
  PyramidLp inscribed, circumscribed;
  // Feasible inscribed LP: the resultant force at each contact point (contact, point) on stone `a`.
  std::vector<std::vector<Point3>> forces;
  // Friction bracket: the inscribed pyramids contain the Coulomb cones of friction² ≥ mu_in_sq and
  // the circumscribed ones lie inside those of friction² ≤ mu_out_sq (exact, over all contacts).
  Rational mu_in_sq, mu_out_sq;
  // Per free stone (index into stones; fixed stones have none): free_stones[k] -> stone_verdicts[k].
  std::vector<StoneVerdict> stone_verdicts;
  // NOT_ADMISSIBLE pile: the free stones whose six Farkas rows are not all 0 (the stones the
  // certificate's virtual motion moves), ascending index.
  std::vector<std::size_t> farkas_stones;
};

StabilityReport stability(const Scene& scene, const StabilityOptions& options);
// JSON writer: packoracle/stability_json.hpp (src/io/stability_json.cpp).

}  // namespace packoracle
