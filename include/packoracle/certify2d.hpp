// packoracle/certify2d.hpp — exact certification of 2D layouts (issue #3, docs/certify2d.md).
// Number model: every coordinate, translation, angle and strip size is an exact rational, read
// from its text under the chosen NumberModel (decimal / binary64 / binary32) by the format
// readers (layout_formats.hpp). Rotations by multiples of 90° are exact; any other angle is
// replaced by a rigorous MPFR enclosure of (cos θ, sin θ) and a check that depends on the
// unknown digits is UNDECIDED (never a guess). No epsilon decides anything; --spacing and
// --margin are user tolerances and are echoed in the output.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "packoracle/rational.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::certify {

// An item type: the source shape in its own frame (rotation is about this frame's origin).
struct ItemType {
  std::string id;                    // as written in the input (jagua: the numeric id)
  Polygon shape;                     // validated
  long demand = 1;                   // copies required
  // Allowed rotation angles in degrees, reduced to [0, 360); nullopt = any angle (continuous).
  std::optional<std::vector<Rational>> orientations;
  std::optional<long> min_quality;   // BPP quality zones (§7.6 of the ESICUP README)
};

// One placed item: item type `item` rotated by `rotation_deg` about its origin, then translated
// (x' = R·x + t, the jagua-rs convention), in container `container`. Frahan layouts give the
// placed polygon itself (`placed`, already in sheet coordinates) and item = npos.
struct Placement {
  static constexpr size_t npos = static_cast<size_t>(-1);
  size_t item = npos;
  Rational rotation_deg = 0;
  Point2 translation{Rational(0), Rational(0)};
  size_t container = 0;
  std::optional<Polygon> placed;
};

struct Zone {
  long quality = 0;
  Polygon shape;
};

struct Container {
  std::string id;
  Polygon shape;            // outer ring + holes (defects, forbidden to every item)
  std::vector<Zone> zones;  // quality zones (BPP)
  long stock = -1;          // number of copies available (-1 = unlimited)
  bool is_rectangle = false;  // [x0,x1]×[y0,y1] axis-aligned (fast containment)
};

// A number the layout claims about itself (density, utilization, counts), kept as its text.
struct Claim {
  std::string name;     // "density", "util_stock_pct", "placed", "overlap_pairs", ...
  std::string text;     // the claimed value as written
  std::string source;   // where the claim comes from (solution JSON, a report section)
};

enum class LayoutKind { strip, sheet, bins };
enum class DemandRule { exact, at_most };  // at_most: knapsack / oversubscribed (Frahan)

struct Layout {
  std::string name;          // Frahan: the claimed layout name; else the file stem
  std::string format;        // "packoracle", "jagua-spp", "jagua-bpp", "frahan"
  LayoutKind kind = LayoutKind::sheet;
  std::vector<ItemType> items;
  std::vector<Container> containers;  // strip/sheet: exactly one
  std::vector<Placement> placements;
  DemandRule demand_rule = DemandRule::exact;
  std::optional<long> max_total_items;  // Frahan: Σ quantity (placed polygons carry no part id)
  std::optional<Rational> strip_width, strip_height;  // strip packing
  std::vector<Claim> claims;
  std::string instance_path;  // echoed
};

enum class Touching { allowed, forbidden };
enum class Verdict { feasible, infeasible, undecided };
constexpr const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::feasible: return "feasible";
    case Verdict::infeasible: return "infeasible";
    case Verdict::undecided: return "undecided";
  }
  return "?";
}

struct Options {
  NumberModel numbers = NumberModel::decimal;  // echoed only (the readers applied it)
  Touching touching = Touching::allowed;
  Rational spacing = 0;  // σ: clearance² between items must be ≥ σ²
  Rational margin = 0;   // m: clearance² to the container boundary must be ≥ m²
  int mpfr_bits = 256;   // precision of the cos/sin enclosures for non-quarter-turn angles
  bool compute_union = true;  // union area of placed items when some overlap
};

// What the SVG / SMT writers need besides the typed records.
struct Figure {
  std::vector<Polygon> containers;      // per container
  std::vector<Polygon> placed;          // placed item polygons (midpoint rotation if enclosed)
  std::vector<size_t> placed_container;
  std::vector<Polygon> overlap_regions;  // exact A∩B pieces of every overlapping pair
  std::vector<Polygon> outside_regions;  // item minus container / item ∩ hole pieces
  std::vector<Point2> witnesses;
};

// --- the typed result (issue #9 "typed results first") -----------------------------------------
// Number model of the Report: every figure is an exact GMP rational. Where a placement's rotation
// is not a multiple of 90° the figure is a Measure holding an Enclosure instead: rigorous bounds
// lower ≤ true value ≤ upper (docs/certify2d.md §3). `band` values are the exact rotation radii.
// The kernel builds these values; JSON and text are written from them by src/io/certify_json.cpp.
struct Enclosure {
  Rational lower, upper;
};
using Measure = std::variant<Rational, Enclosure>;  // exact value, or enclosure when inexact

enum class CheckStatus { pass, fail, undecided, not_checkable, not_requested, allowed };
constexpr const char* to_string(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::undecided: return "undecided";
    case CheckStatus::not_checkable: return "not_checkable";
    case CheckStatus::not_requested: return "not_requested";
    case CheckStatus::allowed: return "allowed";
  }
  return "?";
}

struct Checks {  // one status per check, in output order
  CheckStatus shapes_valid = CheckStatus::pass, demand = CheckStatus::pass, orientation = CheckStatus::pass;
  CheckStatus containment = CheckStatus::pass, holes = CheckStatus::pass, quality_zones = CheckStatus::pass;
  CheckStatus overlap = CheckStatus::pass, touching = CheckStatus::allowed, spacing = CheckStatus::not_requested;
  CheckStatus margin = CheckStatus::not_requested;
};

// Violation records, one type per kind. `item` = placement index; `item_id` = its item type's id
// (Frahan raw polygons: the placement index as text). Witnesses are exact points, verified with
// exact predicates before they are reported.
struct DemandViolation {  // copies placed ≠ demand (exact rule) or Σ placed > available (at_most)
  DemandRule rule = DemandRule::exact;
  std::string item_id;     // exact rule: the item type; at_most: empty
  long required = 0;       // exact: demand; at_most: available
  long placed = 0;
  bool missing() const { return placed < required; }  // else "extra"
};
struct StockViolation {  // more copies of a bin used than its stock
  std::string bin_id;
  long stock = 0, used = 0;
};
struct OrientationViolation {
  size_t item = 0;
  std::string item_id;
  Rational rotation, rotation_mod_360;
  std::vector<Rational> allowed;
};
struct OutsideViolation {  // part of the item lies outside the container's outer ring
  size_t item = 0;
  std::string item_id;
  std::optional<size_t> bin;  // bins layouts: the container index
  Measure area_outside;
  Point2 witness;  // strictly inside the item, strictly outside the container
};
struct HoleViolation {
  size_t item = 0;
  std::string item_id;
  size_t hole = 0;
  Measure area;    // area of item ∩ hole
  Point2 witness;  // strictly inside both
};
struct ZoneViolation {
  size_t item = 0;
  std::string item_id;
  size_t zone = 0;
  long zone_quality = 0;
  std::optional<long> min_quality;
  Measure area;    // area of item ∩ zone
  Point2 witness;  // strictly inside both
};
struct MarginViolation {
  size_t item = 0;
  std::string item_id;
  Measure distance2;  // squared distance item → container boundary
  Rational margin2;
};
struct OverlapViolation {
  std::array<size_t, 2> items{};
  std::array<std::string, 2> item_ids;
  Measure area;    // area of A ∩ B
  Point2 witness;  // strictly inside both
};
struct TouchingViolation {  // --touching forbidden
  std::array<size_t, 2> items{};
  std::array<std::string, 2> item_ids;
  std::optional<Point2> contact;  // a vertex of one on the other's boundary
};
struct ClearanceViolation {
  std::array<size_t, 2> items{};
  std::array<std::string, 2> item_ids;
  Measure distance2;  // squared clearance
  Rational spacing2;
};
using Violation = std::variant<DemandViolation, StockViolation, OrientationViolation, OutsideViolation, HoleViolation,
                               ZoneViolation, MarginViolation, OverlapViolation, TouchingViolation, ClearanceViolation>;
enum class ViolationKind { demand, stock, orientation, outside_container, in_hole, quality_zone, margin, overlap, touching, clearance };
inline ViolationKind kind_of(const Violation& v) { return static_cast<ViolationKind>(v.index()); }
constexpr const char* to_string(ViolationKind k) {
  constexpr const char* names[] = {"demand", "stock", "orientation", "outside_container", "in_hole",
                                   "quality_zone", "margin", "overlap", "touching", "clearance"};
  return names[static_cast<int>(k)];
}

// A check the enclosures could not decide (verdict undecided unless something else fails).
enum class UndecidedCheck { containment, in_hole, quality_zone, margin, overlap, clearance };
constexpr const char* to_string(UndecidedCheck c) {
  constexpr const char* names[] = {"containment", "in_hole", "quality_zone", "margin", "overlap", "clearance"};
  return names[static_cast<int>(c)];
}
struct Undecided {
  UndecidedCheck check = UndecidedCheck::overlap;
  std::vector<size_t> items;          // 1 placement (item checks) or 2 (pair checks)
  std::vector<std::string> item_ids;  // their item type ids
  std::optional<size_t> hole, zone;   // in_hole / quality_zone
  std::string reason;
  Rational band;                       // rotation radius (sum of both for pairs)
  std::optional<Enclosure> clearance2;  // overlap: enclosure of the true squared clearance
};

struct InexactRotation {  // a placement whose cos/sin are enclosed, not exact
  size_t item = 0;
  std::string item_id;
  Rational rotation;
  Rational enclosure_width;     // width of the cos/sin enclosure intervals
  Rational displacement_bound;  // the radius r of docs/certify2d.md §3
};

struct StripMetrics {
  Rational length, height, density;
  std::optional<Rational> used_length;  // nullopt when some rotation is enclosed
};
struct Metrics {
  long placed_count = 0;
  Rational placed_area, container_area, utilization;
  std::optional<StripMetrics> strip;  // strip packing with width and height
  Measure max_overlap_area = Rational(0);
  std::optional<Measure> union_area;  // nullopt: not computed
  long contained_count = 0;
};

// A claim of the layout compared with the exact figure (docs/certify2d.md §2.7).
struct ClaimCheck {
  std::string name, source, text;  // text: the claim as written
  // a value claim: claimed = the text read exactly, compared to the digits given
  std::optional<Rational> claimed_value, exact_value;
  int digits = 0;
  // a count claim ("n" or "n/m": the numerator is compared)
  std::optional<long> claimed_count, exact_count;
  bool agrees = false;
  std::string note;
};

struct Report {
  Verdict verdict = Verdict::feasible;
  std::string layout_name, format;
  std::optional<std::string> instance;  // echoed when it is not the layout file itself (set by the CLI)
  Options options;                      // echo
  Checks checks;
  std::vector<Violation> violations;    // in check order: demand, stock, orientation, per item, per pair
  std::vector<Undecided> undecided;
  std::vector<InexactRotation> inexact_rotations;
  long overlapping_pairs = 0, touching_pairs = 0, container_violations = 0, hole_violations = 0;
  long clearance_violations = 0, demand_violations = 0, orientation_violations = 0;
  long zone_violations = 0, undecided_checks = 0, candidate_pairs = 0;
  Metrics metrics;
  std::vector<ClaimCheck> claims;
  Figure figure;
};

// Certifies one layout. Throws packoracle::Error for invalid input (exit 3).
Report certify(const Layout& layout, const Options& options);

// A placed item's exact polygon when its rotation is a multiple of 90°; otherwise the polygon
// under the midpoint (cos, sin) of the enclosure, with `radius` bounding how far any point of
// the true placed item can be from its image under the midpoint map (docs/certify2d.md §3).
struct PlacedShape {
  Polygon polygon;
  Rational radius = 0;   // 0 = exact
  bool exact = true;
  Rational enclosure_width = 0;  // width of the cos/sin enclosure intervals
};
PlacedShape place(const Polygon& shape, const Rational& rotation_deg, const Point2& t, int mpfr_bits = 256);

// θ mod 360 in [0, 360), exactly.
Rational reduce_degrees(const Rational& deg);

// Rigorous enclosure of cos/sin of θ degrees: lo ≤ cos θ ≤ hi etc. (MPFR, directed rounding).
struct TrigEnclosure {
  Rational cos_lo, cos_hi, sin_lo, sin_hi;
};
TrigEnclosure trig_enclosure(const Rational& deg, int bits);

// Does the exact value agree with the claimed decimal text to the digits given? True iff
// |exact − claimed| ≤ ½·10^(−d), d = number of decimals written (exponent taken into account).
bool agrees_to_digits_given(const Rational& exact, const std::string& claimed_text, int* digits = nullptr);

}  // namespace packoracle::certify
