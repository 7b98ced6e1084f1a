// diff3d: a peer's scene judged exactly (issue #10; docs/stability.md §diff3d). Oracles: hand-derived
// values — a unit cube 1/4 above the floor has drop 1/4; cubes [0,1]³ and [0,1]³ + (1/2, 1/4, 0) overlap
// in [1/2,1]×[1/4,1]×[0,1], volume 3/8; a quarter turn about z moves the cube's vertex (1,1,z) to
// (−1,1,z): displacement 2, |ΔR| = 1.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/diff3d.hpp"
#include "packoracle/diff3d_json.hpp"
#include "packoracle/scene3d_json.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

TEST_CASE("diff3d: a cube left 1/4 above the floor has drop 1/4; against the floor pose it moved 1/4", "[diff3d]") {
  const Scene hover = read_scene(fixture("diff3d/hover.json"));
  const Scene floor = read_scene(fixture("diff3d/floor.json"));
  const Diff3dReport r = diff3d(hover, &floor);
  REQUIRE(r.stones.size() == 1);
  REQUIRE(r.stones[0].drop);
  CHECK(*r.stones[0].drop == Q("1/4"));
  CHECK(r.stones[0].drop_event == DropEvent::floor);
  CHECK_FALSE(r.at_rest);
  CHECK(r.stones_with_drop == 1);
  CHECK(r.drop_max == Q("1/4"));
  REQUIRE(r.stones[0].pose);
  CHECK(r.stones[0].pose->translation_delta == Point3{0, 0, Q("1/4")});
  CHECK(r.stones[0].pose->displacement_max == Q("1/4"));
  CHECK(r.stones[0].pose->rotation_delta_max == 0);
  CHECK_FALSE(r.poses_identical);
  const Diff3dReport f = diff3d(floor, &floor);
  CHECK(f.at_rest);
  CHECK(f.poses_identical);
  CHECK(f.displacement_max == 0);
  REQUIRE(f.stones[0].drop);
  CHECK(*f.stones[0].drop == 0);
}

TEST_CASE("diff3d: two cubes overlapping by 3/8, a third hovering 1/10, a quarter turn", "[diff3d]") {
  const Scene s = read_scene(fixture("diff3d/overlap.json"));
  const Diff3dReport r = diff3d(s, nullptr, 2);
  REQUIRE(r.stones.size() == 3);
  CHECK(r.overlapping_pairs == 1);
  CHECK(r.stones[0].interpenetration == Q("3/8"));
  CHECK(r.stones[1].interpenetration == Q("3/8"));
  REQUIRE(r.stones[0].overlaps.size() == 1);
  CHECK(r.stones[0].overlaps[0].with == 1);
  CHECK(r.stones[2].interpenetration == 0);
  CHECK(r.interpenetration_total == Q("3/8"));
  REQUIRE(r.stones[2].drop);
  CHECK(*r.stones[2].drop == Q("1/10"));
  CHECK(r.stones[0].drop_event == DropEvent::overlap);
  CHECK_FALSE(r.at_rest);
  CHECK(dump(to_json(r, s, nullptr)) == dump(to_json(diff3d(s, nullptr, 1), s, nullptr)));  // --jobs independent
  const Scene turned = read_scene(fixture("diff3d/turned.json"));
  const Scene floor = read_scene(fixture("diff3d/floor.json"));
  const Diff3dReport t = diff3d(turned, &floor);
  REQUIRE(t.stones[0].pose);
  CHECK(t.stones[0].pose->rotation_delta_max == 1);
  CHECK(t.stones[0].pose->displacement_max == 2);
  CHECK(t.stones[0].pose->translation_delta == Point3{0, 0, 0});
  CHECK(t.at_rest);  // on the floor, alone
  // ids missing on either side
  const Diff3dReport m = diff3d(s, &floor);
  CHECK(m.missing_in_reference == std::vector<std::string>{"b", "c"});
  CHECK(m.missing_in_peer.empty());
  CHECK_FALSE(m.poses_identical);
}

// Property: two unit cubes a = [0,1]³ + (0, 0, za), b = a's copy + d. Oracle (closed form, no mesh
// code): vol(a ∩ b) = Π_k max(0, 1 − |d_k|); the drop of a stone that overlaps nothing is its height
// above the floor or above the other cube when their xy squares overlap with positive area.
// Offsets: exact touching (|d| = 1), 1/8 grid, binary64-read decimals (0.1 = its double), ulp nudges.
TEST_CASE("diff3d: random cube pairs, exact volumes and drops against the closed form", "[diff3d][property]") {
  rc::prop("box overlap volume and drop", [] {
    auto coord = [](int lo, int hi) {
      const int kind = *rc::gen::inRange(0, 4);
      Rational g(*rc::gen::inRange(lo * 8, hi * 8 + 1), 8);
      g.canonicalize();  // gmpxx's (num, den) constructor does not
      if (kind == 0) return Rational(*rc::gen::inRange(lo, hi + 1));                       // touching / coincident faces
      if (kind == 1) return Rational(g);                                                      // 1/8 grid
      if (kind == 2) return Rational(to_double(g) + 0.1);                                     // binary64 value of a decimal
      return Rational(std::nextafter(to_double(g), 10.0));                                   // one ulp past the grid
    };
    const Rational za = Rational(abs(coord(0, 2))), dx = coord(-1, 1), dy = coord(-1, 1), dz = coord(-1, 1);
    const Rational zb = za + dz < 0 ? Rational(0) : Rational(za + dz);
    const std::string doc = "{\"container\": {\"box\": {\"min\": [-3, -3, 0], \"max\": [5, 5, 8]}}, \"stones\": ["
                            "{\"id\": \"a\", \"mesh\": \"../settle/cube.off\", \"pose\": {\"translation\": [0, 0, \"" + to_string(za) + "\"]}},"
                            "{\"id\": \"b\", \"mesh\": \"../settle/cube.off\", \"pose\": {\"translation\": [\"" + to_string(dx) + "\", \"" +
                            to_string(dy) + "\", \"" + to_string(zb) + "\"]}}]}";
    const Scene s = read_scene_json(parse_json_exact(doc, "p"), fixture("diff3d"));
    const Diff3dReport r = diff3d(s);
    RC_LOG() << doc << " drops " << (r.stones[0].drop ? to_string(*r.stones[0].drop) : "none") << " "
             << (r.stones[1].drop ? to_string(*r.stones[1].drop) : "none") << "\n";
    auto ov = [](const Rational& d) { return std::max(Rational(0), Rational(1 - abs(d))); };
    const Rational vol = ov(dx) * ov(dy) * ov(Rational(zb - za));
    RC_ASSERT(r.stones[0].interpenetration == vol);
    RC_ASSERT(r.interpenetration_total == vol);
    RC_ASSERT(r.overlapping_pairs == (sgn(vol) > 0 ? 1u : 0u));
    if (sgn(vol) == 0) {
      const bool xy = sgn(ov(dx)) > 0 && sgn(ov(dy)) > 0;  // xy squares overlap with positive area
      const Rational drop_a = xy && zb + 1 <= za ? Rational(za - zb - 1) : za;
      const Rational drop_b = xy && za + 1 <= zb ? Rational(zb - za - 1) : zb;
      RC_ASSERT(r.stones[0].drop && *r.stones[0].drop == drop_a);
      RC_ASSERT(r.stones[1].drop && *r.stones[1].drop == drop_b);
    }
  });
}
