// Private pieces of the exact nester (src/nest2d/nest.cpp; issue #8, docs/nest.md). Not public API;
// the tests include it for the order and lexicographic-minimum helpers.
// Number model: exact rationals.
#pragma once
#include <vector>

#include "packoracle/nest.hpp"
#include "packoracle/region.hpp"

namespace packoracle::nest::detail {

// The lexicographic minimum of a closed region under `rule` (xy: x then y; yx: y then x), attained at
// a face vertex, an edge end or a point; false if the region is empty.
bool region_lexmin(const Region& r, Rule rule, Point2& out);
// Is a strictly before b under `rule`?
bool rule_less(Rule rule, const Point2& a, const Point2& b);
// The local dimension of the closed region at p (2 on a face, else 1 on an edge, else 0).
int dimension_at(const Region& r, const Point2& p);

// One copy of one item type, in nesting order.
struct PartRef {
  size_t item = 0;
  long copy = 0;
};
// The order of kind `k` over the instance's copies (k = shuffle uses `seed`): area, perimeter,
// bounding-box area, longest edge, each descending with ties by input index; copies of a type stay
// consecutive (shuffles permute every copy).
std::vector<PartRef> make_order(const certify::Layout& instance, OrderKind k, unsigned long long seed);

}  // namespace packoracle::nest::detail
