// packoracle/geometry2d_json.hpp — readers and writers of the 2D kernel values (issue #9): the
// documents of `validate`, `nfp`, `ifp` and `feasible` (docs/formats.md). The kernels
// (src/nest2d, src/geom2d) build Polygon / Nfp / Region / FeasibleResult; these only format them.
// Number model: exact rationals as "p/q" strings; the double beside an exact value is display only.
// Regions are written in canonical order (canonicalize, region.hpp) whatever order they come in.
#pragma once
#include <utility>
#include <string>

#include "packoracle/json_io.hpp"
#include "packoracle/nest2d.hpp"

namespace packoracle {

// {"valid": true, "numbers", "shape": {"outer", "holes"}, "area", "area_double"}
OrderedJson validate_document(const Polygon& shape, NumberModel numbers);
// {"closure": REGION (faces only), "cracks": {"edges", "points"}}
// The NFP's closure and its cracks as two canonical Regions: the order both the JSON and the SVG write.
std::pair<Region, Region> canonical_nfp_regions(const Nfp& n);
OrderedJson to_json(const Nfp& n);
OrderedJson nfp_document(const Nfp& n);       // {"nfp": to_json(n)}
OrderedJson ifp_document(const Region& ifp);  // {"ifp": REGION}
// {"feasible": REGION, "bottom_left", "bottom_left_double", "dimension", "exact", "clearance"} and,
// when !decided, "verdict": "undecided" and "reason". Throws internal when bottom_left is present
// but F is empty or vice versa.
OrderedJson to_json(const FeasibleResult& r, const Rational& clearance);

// The problem document {"sheet": SHAPE, "obstacles": [SHAPE...], "moving": SHAPE, "clearance": σ}
// (error items: sheet -1, obstacles 0..n-1, moving n; `where` names the document in messages).
FeasibleProblem read_feasible_problem(const Json& doc, NumberModel model, const std::string& where);

}  // namespace packoracle
