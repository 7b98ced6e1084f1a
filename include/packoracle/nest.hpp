// packoracle/nest.hpp — the exact reference nester (issue #8, §1.5–1.8; docs/nest.md).
// A deterministic bottom-left-fill: parts in a fixed order, each at p* = the lexicographic minimum
// of the CLOSED feasible set F (exact slots and exact fits included) over its allowed rotations.
// Number model: exact rationals throughout (GMP); quarter turns are exact; another angle θ is
// realised by the rational rotation ((1−t²)/(1+t²), 2t/(1+t²)), t = a dyadic rational near
// tan(θ'/2) (docs/nest.md §3 states the angle error bound). Every result is certified by
// certify::certify in-process. No CGAL types here.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "packoracle/certify2d.hpp"

namespace packoracle::nest {

// Lexicographic rule for p*: yx = min y, then x (sheets, bins); xy = min x, then y (strips).
enum class Rule { yx, xy };
constexpr const char* to_string(Rule r) { return r == Rule::yx ? "yx" : "xy"; }

// How the K orders of --orders are built (§1.5 multi-start): 0 area, 1 perimeter, 2 bbox area,
// 3 longest edge (each descending, ties by input index), then seeded shuffles.
enum class OrderKind { area, perimeter, bbox_area, longest_edge, shuffle };
constexpr const char* to_string(OrderKind k) {
  constexpr const char* names[] = {"area", "perimeter", "bbox_area", "longest_edge", "shuffle"};
  return names[static_cast<int>(k)];
}

// Placement rule (§1.6): bottom_left = p* of F; boundary = the verified vertex of F with the largest
// rim-contact score c(p) − 2|A(p) ∩ O| if its contact passes c ≥ κ·min(per(B), P), else p*
// (docs/nest.md §9). Lengths (square roots) are compared exactly.
enum class Mode { bottom_left, boundary };
constexpr const char* to_string(Mode m) { return m == Mode::bottom_left ? "bottom-left" : "boundary"; }

struct Options {
  std::optional<Rule> rule;     // default: xy for strips, yx otherwise
  Mode mode = Mode::bottom_left;
  Rational kappa = Rational(1, 4);  // boundary mode: the acceptance fraction κ ≥ 0
  // boundary mode: the contact tolerance τ ≥ 0 (docs/nest.md §9); unset = 0 (exact contact, not echoed)
  std::optional<Rational> tolerance;
  Rational spacing = 0;         // σ between parts
  Rational margin = 0;          // m to the container boundary
  int orders = 1;               // K
  unsigned long long seed = 1;  // base seed of the shuffles: order k ≥ 4 uses seed + (k − 4)
  int jobs = 1;                 // threads over the orders (output identical for every value)
  double time_limit = 0;        // seconds of wall time for the whole nest; 0 = none
  int angle_bits = 24;          // t = round(tan(θ/2)·2^bits)/2^bits for non-quarter angles
  // Progress callback (stderr in the CLI): called after every placement step of every order.
  std::function<void(int order, long placed, long total, const Rational& best_utilization)> progress;
};

struct PlacedPart {
  size_t item = 0;            // item type index
  long copy = 0;              // copy number of that type (0-based)
  Rational rotation_deg = 0;  // the allowed angle the placement realises
  bool exact_angle = true;    // false: realised by the rational rotation below (angle_error_bound)
  Rational cos_t = 1, sin_t = 0;  // the exact rotation used (cos² + sin² = 1)
  Point2 translation{Rational(0), Rational(0)};
  size_t container = 0;       // bins: index into NestResult::bins
  int dimension = 2;          // dimension of the part of F that p* lies in (2, 1, 0)
  bool by_boundary = false;   // boundary mode: placed by the rim-contact rule (else bottom-left)
  Polygon placed;             // exact placed polygon
};

enum class UnplacedReason { no_fit, undecided, not_tried };
constexpr const char* to_string(UnplacedReason r) {
  return r == UnplacedReason::no_fit ? "no_fit" : r == UnplacedReason::undecided ? "undecided" : "not_tried";
}
struct UnplacedPart {
  size_t item = 0;
  long copy = 0;
  UnplacedReason reason = UnplacedReason::no_fit;
};

struct OrderSummary {  // one start of the multi-start
  int index = 0;
  OrderKind kind = OrderKind::area;
  std::optional<unsigned long long> seed;  // shuffles only
  bool complete = false;                    // every part tried (the budget did not stop it)
  long placed = 0;
  Rational placed_area = 0;
  std::optional<Rational> strip_length;
  long bins_used = 0;
};

struct Stats {  // of the chosen order (deterministic counts)
  long steps = 0, rotations_tried = 0, rotations_pruned = 0, feasible_calls = 0;
  long nfp_computed = 0, nfp_reused = 0, obstacles_skipped = 0, undecided_candidates = 0;
  // boundary mode: vertices scored, placements by the rim rule, fallbacks to bottom-left, rim-full skips
  long boundary_candidates = 0, boundary_placements = 0, boundary_fallbacks = 0, rim_full_skips = 0;
};

struct NestResult {
  certify::LayoutKind kind = certify::LayoutKind::sheet;
  Rule rule = Rule::yx;
  Options options;                     // echo (progress ignored)
  std::vector<PlacedPart> placements;  // in placement order
  std::vector<UnplacedPart> unplaced;
  bool complete = true;                // every part of the chosen order was tried
  bool budget_exhausted = false;
  int chosen_order = 0;
  std::vector<OrderSummary> orders;
  std::vector<size_t> bins;            // bins: container index (in the instance) of each opened bin
  // Exact objective (§1.7). placed_area = area(∪A_k) (interior-disjoint parts; a part's own holes
  // are not part of its area, so a part nested in a host's hole is counted once).
  Rational placed_area = 0, container_area = 0, utilization = 0;
  std::optional<Rational> strip_length, strip_height, density;  // strip packing
  Stats stats;
  certify::Layout layout;    // the layout certified (demand = copies placed; see docs/nest.md §5)
  certify::Report report;    // its certificate (verdict feasible, else nest throws internal)
  Rational max_angle_error_bound = 0;  // radians, over the non-quarter placements (0 if none)
};

// Nests the instance (placements ignored). Throws Error(invalid_argument) for unsupported input,
// Error(internal) if the certificate is not feasible.
NestResult nest(const certify::Layout& instance, const Options& options);

// The rational rotation realising θ degrees (§3 of docs/nest.md): exact (cos, sin) with cos²+sin² = 1,
// and a rigorous bound on |angle − θ| in radians. Quarter turns are exact (error 0).
struct RationalRotation {
  Rational cos_t, sin_t, error_bound;
  int quarter_turns = 0;  // the exact quarter-turn part
  bool exact = true;
};
RationalRotation rational_rotation(const Rational& deg, int bits);

}  // namespace packoracle::nest
