// proxy-check (issue #4, part A): constructed cases with known exact answers.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <rapidcheck/catch.h>

#include "packoracle/mesh_check.hpp"
#include "packoracle/proxy_json.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "tests/test_support.hpp"
#include "tests/geom3d/box_mesh.hpp"

using namespace packoracle;
using packoracle::test::fixture;

namespace {
Mesh fx(const std::string& name) { return read_mesh(fixture("geom3d/" + name)); }
std::string q(const Rational& x) { return to_string(x); }
}  // namespace

TEST_CASE("proxy: two boxes covering 3/4 of the cube miss exactly 1/4 of its volume", "[proxy]") {
  const ProxyReport r = proxy_check(fx("proxy_cube2.obj"), {fx("proxy_piece_a.obj"), fx("proxy_piece_b.obj")});
  CHECK(q(r.mesh_volume) == "8");
  CHECK(q(r.union_volume) == "6");
  CHECK(q(r.missed_volume) == "2");
  CHECK(q(r.missed_volume / r.mesh_volume) == "1/4");
  CHECK(q(r.false_volume) == "0");
  CHECK(r.all_convex);
  REQUIRE(r.pieces.size() == 2);
  CHECK(q(r.pieces[1].hull_volume) == "2");
}

TEST_CASE("proxy: a piece sticking out by a known volume gives that false volume", "[proxy]") {
  const ProxyReport r = proxy_check(fx("proxy_cube2.obj"),
                                    {fx("proxy_piece_a.obj"), fx("proxy_piece_b.obj"), fx("proxy_piece_c.obj")});
  CHECK(q(r.missed_volume) == "0");
  CHECK(q(r.false_volume) == "2");
  CHECK(q(r.union_volume) == "10");
  const OrderedJson j = to_json(r);
  CHECK(j["false_volume"] == "2");
}

// Issue #14: pieces that overlap each other and the outside, so a union that ignored overlaps
// (Σ piece volumes = 13) or a difference that ignored the mesh would give other numbers.
// M = [0,2]^3; P1 = [0,2]^2×[0,3/2] (6), P2 = [0,2]×[0,1]×[1/2,2] (3), P3 = [1,3]×[1,2]×[1,3] (4).
// Hand: P1∩P2 = [0,2]×[0,1]×[1/2,3/2] (2), P1∩P3 = [1,2]^2×[1,3/2] (1/2), P2∩P3 = a face (0):
// vol ∪ = 6+3+4−2−1/2 = 21/2. Uncovered part of M: [0,2]×[1,2]×[3/2,2] minus P3's [1,2]×[1,2]×[3/2,2]
// = 1/2 (missed). P3 outside M: 4 − vol([1,2]^2×[1,2]) = 3 (false); check 8 − 1/2 + 3 = 21/2.
TEST_CASE("proxy: overlapping pieces, hand-derived union, missed and false volumes", "[proxy]") {
  const ProxyReport r = proxy_check(
      fx("proxy_cube2.obj"), {fx("proxy_overlap_p1.obj"), fx("proxy_overlap_p2.obj"), fx("proxy_overlap_p3.obj")});
  CHECK(q(r.union_volume) == "21/2");
  CHECK(q(r.missed_volume) == "1/2");
  CHECK(q(r.false_volume) == "3");
  CHECK(r.all_convex);
}

// Issue #14 item 8: the stone's own convex hull as proxy. dented_cube.obj = [0,4]^3 minus two
// pyramids (base 1×1, depth 1: 1/3 each) sharing the top edge x = 2, y ∈ [1,2]; hull = [0,4]^3.
// hull \ stone is two pyramids sharing an edge (no manifold Boolean result: the old code gave
// resource_limit, seen failing), but the answer is definite: missed 0, false = 64 − 190/3 = 2/3.
TEST_CASE("proxy: a stone's own convex hull is conservative with false volume hull − stone", "[proxy]") {
  const Mesh stone = fx("dented_cube.obj");
  REQUIRE(check_mesh(stone).valid);
  CHECK(q(mesh_volume(stone)) == "190/3");
  const Mesh hull = convex_hull(stone);
  CHECK(q(mesh_volume(hull)) == "64");
  const ProxyReport r = proxy_check(stone, {hull});
  CHECK(q(r.missed_volume) == "0");
  CHECK(q(r.false_volume) == "2/3");
  CHECK(r.all_convex);
}

// Pieces [0,1]^2×[0,2] and [1,2]^2×[0,2] touch along the edge x = y = 1 only (their union is not a
// manifold: the old code gave resource_limit). Hand: union 4, missed 8 − 4 = 4, false 0.
TEST_CASE("proxy: pieces touching along an edge only are decided", "[proxy]") {
  const ProxyReport r = proxy_check(fx("proxy_cube2.obj"), {fx("proxy_edge_p1.obj"), fx("proxy_edge_p2.obj")});
  CHECK(q(r.union_volume) == "4");
  CHECK(q(r.missed_volume) == "4");
  CHECK(q(r.false_volume) == "0");
  // the Boolean route (used before issue #14) cannot represent this union
  CHECK_THROWS_AS(mesh_union(fx("proxy_edge_p1.obj"), fx("proxy_edge_p2.obj")), Error);
  // and against one of them as the mesh: missed 0, false 2
  const ProxyReport s = proxy_check(fx("proxy_edge_p1.obj"), {fx("proxy_edge_p1.obj"), fx("proxy_edge_p2.obj")});
  CHECK(q(s.missed_volume) == "0");
  CHECK(q(s.false_volume) == "2");
}

TEST_CASE("proxy corpus: an ETH stone's own hull, false volume = vol(hull) − vol(stone)", "[proxy][corpus]") {
  const std::string f = packoracle::test::data_root() + "/eth1100_subset/0068.obj";
  if (!std::ifstream(f)) {
    WARN("skipped: " << f << " not found (set PACKORACLE_DATA)");
    return;
  }
  const Mesh stone = read_mesh(f);
  const Mesh hull = convex_hull(stone);
  const ProxyReport r = proxy_check(stone, {hull});
  CHECK(q(r.missed_volume) == "0");  // stone ⊆ hull
  CHECK(r.false_volume == mesh_volume(hull) - mesh_volume(stone));
  CHECK(sgn(r.false_volume) > 0);
}

TEST_CASE("proxy: a non-convex piece is detected exactly (hull volume 7 vs 6)", "[proxy]") {
  const ProxyReport r = proxy_check(fx("proxy_cube2.obj"), {fx("proxy_piece_l.obj")});
  REQUIRE(r.pieces.size() == 1);
  CHECK_FALSE(r.pieces[0].convex);
  CHECK_FALSE(r.all_convex);
  CHECK(q(r.pieces[0].volume) == "6");
  CHECK(q(r.pieces[0].hull_volume) == "7");
  CHECK(q(r.missed_volume) == "2");
}

TEST_CASE("proxy: a rotated piece with rational coordinates, exact Booleans", "[proxy]") {
  // cube [0,1]^3 against itself rotated by q = (3,0,0,1) (cos = 4/5, sin = 3/5 about z), about (1/2,1/2,0)
  const Mesh cube = fx("cube.obj");
  const Matrix3 r = quaternion_to_matrix(3, 0, 0, 1);
  CHECK(q(r[0][0]) == "4/5");
  CHECK(q(r[1][0]) == "3/5");
  const Point3 c{Rational(1) / 2, Rational(1) / 2, 0};
  const Point3 t{c.x - (r[0][0] * c.x + r[0][1] * c.y), c.y - (r[1][0] * c.x + r[1][1] * c.y), 0};
  const Mesh rot = transformed(cube, r, t);
  REQUIRE(check_mesh(rot).valid);
  const ProxyReport p = proxy_check(cube, {rot});
  // missed = false by symmetry of equal volumes; and the identity vol(A∪B) = vol A + vol B − vol(A∩B)
  CHECK(p.missed_volume == p.false_volume);
  CHECK(sgn(p.missed_volume) > 0);
  CHECK(mesh_volume(mesh_intersection(cube, rot)) == 1 - p.missed_volume);
  CHECK(p.union_volume == 1);  // ∪ pieces = the one piece
  CHECK(mesh_volume(mesh_union(cube, rot)) == 2 - mesh_volume(mesh_intersection(cube, rot)));
  // the intersection of two unit squares rotated by atan(3/4) about the centre is an octagon;
  // area = 1 - 4 corner triangles. Corner triangle legs solve a+b+c = 1 with b/a = 3/4, c = 5a/4:
  // a(1 + 3/4 + 5/4) = 1 → a = 1/3, b = 1/4, area a·b/2 = 1/24; octagon area = 1 − 4/24 = 5/6.
  CHECK(q(mesh_volume(mesh_intersection(cube, rot))) == "5/6");
}

TEST_CASE("proxy inputs must be valid solids (typed error naming the piece)", "[proxy]") {
  try {
    proxy_check(fx("proxy_cube2.obj"), {fx("proxy_piece_a.obj"), fx("open_box.obj")});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::mesh_open);
    CHECK(e.item() == std::optional<long>(1));
  }
}

TEST_CASE("property: union and intersection volumes of random boxes, exact", "[property][proxy]") {
  rc::prop("vol(A∪B) + vol(A∩B) = vol A + vol B", [] {
    auto coord = []() -> Rational { return Rational(*rc::gen::inRange(0, 12)) / 4; };
    auto ext = []() -> Rational { return Rational(*rc::gen::inRange(1, 9)) / 4; };
    auto bx = [&] {
      const Point3 lo{coord(), coord(), coord()};
      return test::box_mesh(lo, {lo.x + ext(), lo.y + ext(), lo.z + ext()});
    };
    const Mesh a = bx(), b = bx();
    if (std::getenv("PACKORACLE_TRACE"))
      std::cerr << "boxes " << to_string(a.vertices[0].x) << ' ' << to_string(a.vertices[0].y) << ' '
                << to_string(a.vertices[0].z) << ' ' << to_string(a.vertices[7].x) << ' ' << to_string(a.vertices[7].y)
                << ' ' << to_string(a.vertices[7].z) << " | " << to_string(b.vertices[0].x) << ' '
                << to_string(b.vertices[0].y) << ' ' << to_string(b.vertices[0].z) << ' ' << to_string(b.vertices[7].x)
                << ' ' << to_string(b.vertices[7].y) << ' ' << to_string(b.vertices[7].z) << std::endl;
    // independent oracle for boxes: vol(A ∩ B) = Π max(0, min(hi) − max(lo)) (vertex 0 = lo, 7 = hi)
    const Point3 &alo = a.vertices[0], &ahi = a.vertices[7], &blo = b.vertices[0], &bhi = b.vertices[7];
    auto overlap = [](const Rational& l0, const Rational& h0, const Rational& l1, const Rational& h1) {
      const Rational w = std::min(h0, h1) - std::max(l0, l1);
      return sgn(w) > 0 ? w : Rational(0);
    };
    const Rational want_i = overlap(alo.x, ahi.x, blo.x, bhi.x) * overlap(alo.y, ahi.y, blo.y, bhi.y) *
                            overlap(alo.z, ahi.z, blo.z, bhi.z);
    // the patch-sum union (proxy-check's method) always answers, touching boxes included
    RC_ASSERT(detail3d::union_volume({a, b}) == mesh_volume(a) + mesh_volume(b) - want_i);
    RC_ASSERT(detail3d::union_volume({b, a}) == mesh_volume(a) + mesh_volume(b) - want_i);
    Rational u, i;
    try {
      u = mesh_volume(mesh_union(a, b));
      i = mesh_volume(mesh_intersection(a, b));
    } catch (const Error& e) {
      RC_PRE(e.code() != ErrorCode::resource_limit);  // boxes touching along an edge only
      throw;
    }
    RC_ASSERT(u + i == mesh_volume(a) + mesh_volume(b));
    RC_ASSERT(i == want_i);
  });
}
