// packoracle/emit_smt.hpp — an SMT-LIB2 certificate for a 2D layout (issue #5,
// `packoracle certify --emit-smt FILE`), so a second, independent tool (z3, cvc5) can confirm a
// feasibility verdict.
// Number model: exact rationals in, exact SMT-LIB rationals out ("(/ p q)", negatives "(- t)");
// no floating point anywhere.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "packoracle/certify2d.hpp"
#include "packoracle/shape.hpp"

namespace packoracle {

// Largest layout emit_smt_layout accepts (the formula grows with items² and edges²).
constexpr std::size_t kMaxSmtLayoutItems = 20;

// Returns a QF_LRA problem over one point (x, y) that is satisfiable exactly when the layout is
// INFEASIBLE: some point lies in the interiors of two items, or in the interior of an item and
// outside the closed container. So `unsat` certifies feasibility (touching is allowed).
// Inputs are validated polygons already at their final positions (outer CCW, holes CW), items
// and container may be non-convex with holes. Exactness argument (also in the emitted header):
// each polygon's interior is encoded exactly on the open vertical slabs between its consecutive
// vertex x-coordinates (a union of open trapezoids); the infeasibility set is OPEN, and a
// non-empty open set is not contained in finitely many vertical lines, so it suffices to look
// for a witness with x different from every vertex x-coordinate.
// Output is deterministic (byte-identical for the same input).
// Throws Error(invalid_argument) for more than kMaxSmtLayoutItems items, or for a polygon whose
// edges cross inside a slab (it was not validated).
//
// `extras` (issue #14): the other checks of the verdict that keep the problem exact. Forbidden
// zones: item i's interior must not meet zone z's interior (an open set again, so the slab
// argument still holds). Counting checks (demand, stock, orientation) are emitted as ground
// arithmetic facts over the numbers of the layout, so `unsat` ⇔ feasible still holds. Spacing,
// margin and forbidden touching are NOT encodable this way (closed or quadratic conditions): the
// CLI refuses them with --emit-smt (usage error).
struct SmtLayoutExtras {
  std::vector<Polygon> zones;                               // at their final positions
  std::vector<std::pair<std::size_t, std::size_t>> forbidden;  // (item index, zone index)
  struct Count {
    std::string what;  // e.g. "demand of item 3" (an SMT comment)
    long placed = 0, required = 0;
    bool at_most = false;  // placed <= required, else placed = required
  };
  std::vector<Count> counts;
  struct Orientation {
    std::size_t item = 0;
    Rational rotation;              // reduced to [0, 360)
    std::vector<Rational> allowed;  // reduced to [0, 360)
  };
  std::vector<Orientation> orientations;
};
std::string emit_smt_layout(const Polygon& container, const std::vector<Polygon>& placed_items,
                            const SmtLayoutExtras& extras = {});

// The certificate of a certified layout (`certify --emit-smt`): the container, the placed
// polygons, the forbidden zones (rule of docs/certify2d.md §2.6) and the counting checks of the
// layout (demand, stock, orientation). The verdict must not depend on --spacing, --margin or
// --touching forbidden (the CLI refuses them). Throws Error(invalid_argument) for several
// containers or inexact (non-quarter-turn) placements.
std::string emit_smt_certificate(const certify::Layout& layout, const certify::Report& report);

}  // namespace packoracle
