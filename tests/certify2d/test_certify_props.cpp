// Property tests for `certify` (issue #3): the filtered narrow phase agrees with two independent
// exact methods — CGAL Boolean intersection area (overlap) and the exact predicates (touching).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;

namespace {
// small integer grid so that touching, shared edges and vertex-on-edge contacts are frequent
Polygon random_quad() {
  const int x = *rc::gen::inRange(0, 6), y = *rc::gen::inRange(0, 6);
  const int w = *rc::gen::inRange(1, 4), h = *rc::gen::inRange(1, 4);
  const int kind = *rc::gen::inRange(0, 3);
  const Rational X(x), Y(y), W(w), H(h);
  if (kind == 0) return make_polygon({{X, Y}, {X + W, Y}, {X + W, Y + H}, {X, Y + H}}, {});
  if (kind == 1) return make_polygon({{X, Y}, {X + W, Y}, {X, Y + H}}, {});
  return make_polygon({{X, Y}, {X + W, Y + H}, {X, Y + H}}, {});  // the other diagonal half
}
}  // namespace

TEST_CASE("certify pair verdicts agree with Booleans and exact predicates", "[property]") {
  rc::prop("overlap iff intersection area > 0; touching iff closed sets meet otherwise", [] {
    const Polygon a = random_quad(), b = random_quad();
    Layout L;
    L.format = "test";
    L.kind = LayoutKind::sheet;
    Container c;
    c.shape = make_polygon({{Rational(-1), Rational(-1)}, {Rational(20), Rational(-1)}, {Rational(20), Rational(20)}, {Rational(-1), Rational(20)}}, {});
    c.is_rectangle = true;
    L.containers.push_back(c);
    L.demand_rule = DemandRule::at_most;
    Placement pa, pb;
    pa.placed = a;
    pb.placed = b;
    L.placements = {pa, pb};
    const Report r = certify::certify(L, Options{});
    const bool overlap = intersection_area(a, b) > 0;
    RC_ASSERT((r.overlapping_pairs == 1) == overlap);
    RC_ASSERT((r.touching_pairs == 1) == (!overlap && intersects(a, b)));
    if (overlap) RC_ASSERT(r.doc["violations"][0]["area"] == to_string(intersection_area(a, b)));
  });
}

TEST_CASE("irrational rotations: far apart is feasible, deep overlap is infeasible, never a guess", "[property]") {
  rc::prop("integer-degree angles that are not quarter turns", [] {
    int deg = *rc::gen::inRange(-719, 720);
    if (deg % 90 == 0) deg += 1;
    const Polygon sq = make_polygon({{Rational(0), Rational(0)}, {Rational(1), Rational(0)}, {Rational(1), Rational(1)}, {Rational(0), Rational(1)}}, {});
    auto layout = [&](long bx) {
      Layout L;
      L.format = "test";
      L.kind = LayoutKind::sheet;
      Container c;
      c.shape = make_polygon({{Rational(-5), Rational(-5)}, {Rational(20), Rational(-5)}, {Rational(20), Rational(20)}, {Rational(-5), Rational(20)}}, {});
      c.is_rectangle = true;
      L.containers.push_back(c);
      ItemType t;
      t.id = "sq";
      t.shape = sq;
      t.demand = 2;
      L.items.push_back(t);
      Placement a, b;
      a.item = b.item = 0;
      a.rotation_deg = deg;
      b.translation = {Rational(bx), Rational(0)};
      L.placements = {a, b};
      return L;
    };
    // the rotated unit square stays within distance √2 of its origin
    const Report far = certify::certify(layout(3), Options{});
    RC_ASSERT(far.verdict == Verdict::feasible);
    RC_ASSERT(far.doc["inexact_rotations"].size() == 1u);
    // an exact copy at the same place: the interiors overlap for every angle
    Layout same = layout(0);
    same.placements[1].rotation_deg = deg + 360;
    const Report deep = certify::certify(same, Options{});
    RC_ASSERT(deep.verdict == Verdict::infeasible);
    RC_ASSERT(deep.overlapping_pairs == 1);
  });
}
