// packoracle/certify2d.hpp — exact certification of 2D layouts (issue #3, docs/certify2d.md).
// Number model: every coordinate, translation, angle and strip size is an exact rational, read
// from its text under the chosen NumberModel (decimal / binary64 / binary32) by the format
// readers (layout_formats.hpp). Rotations by multiples of 90° are exact; any other angle is
// replaced by a rigorous MPFR enclosure of (cos θ, sin θ) and a check that depends on the
// unknown digits is UNDECIDED (never a guess). No epsilon decides anything; --spacing and
// --margin are user tolerances and are echoed in the output.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/json_io.hpp"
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
const char* to_string(Verdict v);

struct Options {
  NumberModel numbers = NumberModel::decimal;  // echoed only (the readers applied it)
  Touching touching = Touching::allowed;
  Rational spacing = 0;  // σ: clearance² between items must be ≥ σ²
  Rational margin = 0;   // m: clearance² to the container boundary must be ≥ m²
  int mpfr_bits = 256;   // precision of the cos/sin enclosures for non-quarter-turn angles
  bool compute_union = true;  // union area of placed items when some overlap
};

// What the SVG / SMT writers need besides the JSON document.
struct Figure {
  std::vector<Polygon> containers;      // per container
  std::vector<Polygon> placed;          // placed item polygons (midpoint rotation if enclosed)
  std::vector<size_t> placed_container;
  std::vector<Polygon> overlap_regions;  // exact A∩B pieces of every overlapping pair
  std::vector<Polygon> outside_regions;  // item minus container / item ∩ hole pieces
  std::vector<Point2> witnesses;
};

struct Report {
  Verdict verdict = Verdict::feasible;
  OrderedJson doc;  // the documented output object (issue #3 schema)
  long overlapping_pairs = 0, touching_pairs = 0, container_violations = 0, hole_violations = 0;
  long clearance_violations = 0, demand_violations = 0, orientation_violations = 0;
  long zone_violations = 0, undecided_checks = 0;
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

// A point strictly inside a validated polygon, constructed exactly (no iteration): the midpoint of
// the first interval of the scan line between the two lowest vertex y's (docs/certify2d.md §2.4).
Point2 interior_point_of(const Polygon& p);

}  // namespace packoracle::certify
