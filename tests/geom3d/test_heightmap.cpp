// heightmap-check (§2.1, issue #4, part A): hand-computed exact profiles.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/heightmap_check.hpp"
#include "packoracle/mesh_check.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;

namespace {
Mesh fx(const std::string& name) { return read_mesh(fixture("geom3d/" + name)); }
std::string q(const Rational& x) { return to_string(x); }
const HeightCell* cell(const HeightmapReport& r, long i, long j) {
  for (const auto& c : r.cells)
    if (c.i == i && c.j == j) return &c;
  return nullptr;
}
}  // namespace

TEST_CASE("heightmap: unit cube is conservative at pitch 1 and 1/2", "[heightmap]") {
  for (const char* h : {"1", "1/2"}) {
    const HeightmapReport r = heightmap_check(fx("cube.obj"), parse_exact(h));
    CHECK(r.non_conservative == 0);
    CHECK(q(r.worst_deficit) == "0");
    for (const auto& c : r.cells) {
      CHECK(q(c.bottom) == "0");
      CHECK(q(c.top) == "1");
    }
  }
  CHECK(heightmap_check(fx("cube.obj"), parse_exact("1/2")).cells_with_solid == 4);
}

TEST_CASE("heightmap: tetrahedron z = 4 - x - y at pitch 1, hand-computed deficits", "[heightmap]") {
  const HeightmapReport r = heightmap_check(fx("tetra4.obj"), 1);
  CHECK(r.i_min == 0);
  CHECK(r.i_max == 3);
  CHECK(r.cells_with_solid == 13);  // 10 cells with i+j <= 3, 3 cells touching at a point
  CHECK(r.non_conservative == 12);
  CHECK(r.cells_without_sample == 3);
  CHECK(q(r.worst_deficit) == "1");
  const HeightCell* c11 = cell(r, 1, 1);
  REQUIRE(c11);
  CHECK(q(c11->top) == "2");          // at the corner (1,1)
  CHECK(q(*c11->sampled_top) == "4/3");  // the centroid of the sloped face
  CHECK(q(c11->deficit) == "2/3");
  const HeightCell* c00 = cell(r, 0, 0);
  REQUIRE(c00);
  CHECK(c00->conservative());
  CHECK(q(c00->top) == "4");
  const HeightCell* c22 = cell(r, 2, 2);  // meets the solid only at the point (2,2,0)
  REQUIRE(c22);
  CHECK_FALSE(c22->sampled_bottom);
  CHECK(q(c22->bottom) == "0");
  CHECK(q(c22->top) == "0");
  const HeightCell* c20 = cell(r, 2, 0);
  REQUIRE(c20);
  CHECK(q(c20->top) == "2");
  CHECK(q(*c20->sampled_top) == "1");  // the cell centre (5/2,1/2) on the sloped face
  CHECK(q(c20->deficit) == "1");
}

TEST_CASE("heightmap: the same tetrahedron upside down has bottom deficits", "[heightmap]") {
  const Mesh m = transformed(fx("tetra4.obj"), quaternion_to_matrix(0, 1, 0, 0), {0, 0, 0});  // y,z -> -y,-z
  const HeightmapReport r = heightmap_check(m, 1);
  CHECK(r.non_conservative == 12);
  CHECK(q(r.worst_deficit) == "1");
  const HeightCell* c = cell(r, 1, -2);  // image of cell (1,1)
  REQUIRE(c);
  CHECK(q(c->bottom) == "-2");
  CHECK(q(*c->sampled_bottom) == "-4/3");
  CHECK(q(c->deficit) == "2/3");
  const OrderedJson j = to_json(r);
  CHECK(j["non_conservative"] == 12);
  CHECK(heightmap_svg(r).find("<svg") == 0);
}

TEST_CASE("property: sampled values never lie outside the exact profile", "[property][heightmap]") {
  const Mesh tetra = read_mesh(fixture("geom3d/tetra4.obj"));
  rc::prop("B <= B_s <= T_s <= T", [&tetra] {
    const int w = *rc::gen::inRange(-5, 6), x = *rc::gen::inRange(-5, 6), y = *rc::gen::inRange(-5, 6),
              z = *rc::gen::inRange(-5, 6);
    RC_PRE(w != 0 || x != 0 || y != 0 || z != 0);
    const Rational h = Rational(*rc::gen::inRange(1, 9)) / 4;
    const Mesh m = transformed(tetra, quaternion_to_matrix(w, x, y, z), {Rational(1) / 3, 0, 0});
    const HeightmapReport r = heightmap_check(m, h);
    for (const auto& c : r.cells) {
      RC_ASSERT(c.bottom <= c.top);
      if (c.sampled_bottom) {
        RC_ASSERT(c.bottom <= *c.sampled_bottom);
        RC_ASSERT(*c.sampled_bottom <= *c.sampled_top);
        RC_ASSERT(*c.sampled_top <= c.top);
      }
    }
  });
}
