// Issue #12 "sliding contacts and identical copies no worse than F log F in faces": identical copies
// (exact volume, verified witness) and the separating-plane certificate for touching contacts, each
// against an independent oracle (hand / divergence-theorem volumes, CGAL's corefinement relation).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <filesystem>

#include "packoracle/certify3d.hpp"
#include "packoracle/scene3d.hpp"
#include "src/pack3d/plane_cert.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "tests/geom3d/grid_box.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::grid_box_mesh;

namespace {

// The relation by the existing exact path alone (corefinement, independent of the plane certificate).
PairRelation corefinement_relation(const Mesh& a, const Mesh& b) {
  const detail3d::SolidIntersection x = detail3d::intersect_solids(a, b, false);
  if (sgn(x.volume) > 0) return PairRelation::overlap;
  return x.surfaces_meet ? PairRelation::touching : PairRelation::separate;
}

// Volume by the divergence theorem, written here: Σ over faces of det(p0, p1, p2) / 6.
Rational divergence_volume(const Mesh& m) {
  Rational v = 0;
  for (const auto& f : m.faces) {
    const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    v += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
  }
  return v / 6;
}

Mesh moved(const Mesh& m, const Matrix3& r, const Point3& t) { return transformed(m, r, t); }

// The same solid written differently: vertices permuted, each face's cycle rotated, faces reversed.
Mesh rewritten(const Mesh& m) {
  Mesh out;
  const std::size_t n = m.vertices.size();
  std::vector<std::uint32_t> to(n);
  for (std::size_t i = 0; i < n; ++i) to[i] = static_cast<std::uint32_t>(n - 1 - i);
  out.vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.vertices[to[i]] = m.vertices[i];
  for (std::size_t k = m.faces.size(); k-- > 0;) {
    const auto& f = m.faces[k];
    const int r = static_cast<int>(k % 3);
    out.faces.push_back({to[f[r]], to[f[(r + 1) % 3]], to[f[(r + 2) % 3]]});
  }
  return out;
}

}  // namespace

TEST_CASE("plane_cert: identical copies overlap by exactly the solid's volume", "[certify3d][plane_cert]") {
  const Mesh box = grid_box_mesh({0, 0, 0}, {2, 1, 3}, 3);  // hand volume 2·1·3 = 6
  const Matrix3 r = quaternion_to_matrix(1, 1, 1, 0);       // [[1,2,2],[2,1,-2],[-2,2,-1]]/3
  const Point3 t{ratio(1, 3), Rational(std::nextafter(0.1, 1.0)), -7};
  for (const Mesh& a : {box, moved(box, r, t)}) {
    const Mesh b = rewritten(a);
    CHECK(detail3d::same_solid(a, b));
    const PairResult p = classify_pair(a, b);
    CHECK(p.relation == PairRelation::overlap);
    CHECK(p.intersection_volume == 6);
    REQUIRE(p.witness);
    // Strictly inside the box: undo the motion exactly (Rᵀ(w − t) when moved) and compare.
    Point3 w = *p.witness;
    if (&a != &box && a.vertices[0] != box.vertices[0]) {
      const Point3 d{w.x - t.x, w.y - t.y, w.z - t.z};
      w = {r[0][0] * d.x + r[1][0] * d.y + r[2][0] * d.z, r[0][1] * d.x + r[1][1] * d.y + r[2][1] * d.z,
           r[0][2] * d.x + r[1][2] * d.y + r[2][2] * d.z};
    }
    CHECK((0 < w.x && w.x < 2 && 0 < w.y && w.y < 1 && 0 < w.z && w.z < 3));
    CHECK(pair_relation(a, b) == PairRelation::overlap);
  }
  // Not identical: one vertex nudged by one binary64 ulp, or the box shifted by 10⁻¹².
  Mesh nudged = box;
  for (Point3& v : nudged.vertices)
    if (v.x == 2 && v.y == 1 && v.z == 3) v.z = Rational(std::nextafter(3.0, 4.0));
  CHECK_FALSE(detail3d::same_solid(box, nudged));
  Mesh shifted = box;
  for (Point3& v : shifted.vertices) v.x += ratio(1, 1000000000000);
  CHECK_FALSE(detail3d::same_solid(box, shifted));
  CHECK(classify_pair(box, shifted).intersection_volume == (2 - ratio(1, 1000000000000)) * 3);
}

TEST_CASE("plane_cert: an identical real stone, at its pose and rigidly moved", "[certify3d][plane_cert][corpus]") {
  const std::filesystem::path p = std::filesystem::path(test::data_root()) / "eth1100_subset" / "0000.obj";
  if (!std::filesystem::exists(p)) PACKORACLE_SKIP("no eth1100_subset stone 0000.obj");
  const Mesh stone = read_mesh(p.string());
  const Rational vol = divergence_volume(stone);
  REQUIRE(sgn(vol) > 0);
  const Mesh m2 = moved(stone, quaternion_to_matrix(3, 1, 2, 1), {ratio(1, 3), ratio(1, 7), ratio(2, 5)});
  for (const Mesh* m : {&stone, &m2}) {
    const PairResult r = classify_pair(*m, rewritten(*m));
    CHECK(r.relation == PairRelation::overlap);
    CHECK(r.intersection_volume == vol);  // a rotation keeps the volume
    REQUIRE(r.witness);
    CHECK(detail3d::ExactSolid(*m).side(*r.witness) == 1);
  }
}

TEST_CASE("plane_cert: gridded boxes along a wall, touching or apart, without corefinement", "[certify3d][plane_cert]") {
  const Mesh a = grid_box_mesh({0, 0, 0}, {1, 1, 1}, 4);
  struct Case {
    Point3 lo, hi;
    PairRelation want;  // hand-derived
  };
  const Rational e = ratio(1, 1000000000000);
  const std::vector<Case> cases = {
      {{1, 0, ratio(1, 2)}, {2, 1, ratio(3, 2)}, PairRelation::touching},    // face contact, offset grid
      {{1, 1, 1}, {2, 2, 2}, PairRelation::touching},                        // edge contact
      {{1 + e, 0, 0}, {2, 1, 1}, PairRelation::separate},                    // 10⁻¹² apart
      {{1, 1 + e, 0}, {2, 2, 1}, PairRelation::separate},                    // on the plane, 10⁻¹² apart
      {{1 - e, 0, 0}, {2, 1, 1}, PairRelation::overlap},                     // 10⁻¹² overlap
  };
  for (const Case& c : cases) {
    const Mesh b = grid_box_mesh(c.lo, c.hi, 3);
    const detail3d::FilterMesh fa = detail3d::filter_mesh(a), fb = detail3d::filter_mesh(b);
    const auto plane = detail3d::separating_plane(a, fa, b, fb);
    // touching needs the plane; 10⁻¹² gaps are also proved by the float filter (boxes apart).
    if (c.want == PairRelation::touching) CHECK(plane);
    if (c.want == PairRelation::overlap) CHECK_FALSE(plane);
    if (plane) CHECK(detail3d::meet_on_plane(a, fa, b, fb, *plane) == (c.want == PairRelation::touching));
    CHECK(classify_pair(a, b).relation == c.want);
    CHECK(pair_relation(a, b) == c.want);
    CHECK(corefinement_relation(a, b) == c.want);
  }
}

TEST_CASE("plane_cert: a box sliding down a gridded wall lands on the ledge below", "[certify3d][plane_cert]") {
  // wall A = [0,1]³ (8×8 grid), ledge C = [1,2]×[0,1]×[-1,-1/4], slider B = [1,2]×[0,1]×[1/3,4/3]:
  // B slides along A's wall (never blocked by A) and stops on C after 1/3 + 1/4 = 7/12 (hand).
  const Mesh a = grid_box_mesh({0, 0, 0}, {1, 1, 1}, 8);
  const Mesh c = grid_box_mesh({1, 0, -1}, {2, 1, -ratio(1, 4)}, 2);
  const Mesh b = grid_box_mesh({1, 0, ratio(1, 3)}, {2, 1, ratio(4, 3)}, 5);
  CHECK_FALSE(drop_against(b, a));
  const auto h = drop_against(b, c);
  REQUIRE(h);
  CHECK(h->t == ratio(7, 12));
  CHECK(h->event == DropEvent::vertex_face);
}

TEST_CASE("plane_cert: wall contacts agree with the corefinement relation", "[certify3d][plane_cert][property]") {
  auto near = [](const Rational& d) -> Rational {  // exact, ±1e-12, binary64 neighbours, binary64-read
    switch (*rc::gen::inRange(0, 5)) {
      case 0: return d;
      case 1: return d + Rational(*rc::gen::element(-1, 1)) * ratio(1, 1000000000000);
      case 2:  // (not at 0: a 2^-1074 coordinate makes the corefinement oracle take minutes)
        if (sgn(d) == 0) return ratio(*rc::gen::element(-1, 1), 1000000000000);
        return Rational(std::nextafter(d.get_d(), *rc::gen::arbitrary<bool>() ? 10.0 : -10.0));
      case 3: return Rational(Rational(d + ratio(*rc::gen::inRange(-9, 10), 10)).get_d());
      default: return d + ratio(*rc::gen::inRange(-5, 6), 4);
    }
  };
  rc::prop("gridded boxes at a wall (rotated, translated) vs corefinement", [&] {
    const int na = *rc::gen::inRange(1, 3), nb = *rc::gen::inRange(1, 4);
    const Mesh a0 = grid_box_mesh({0, 0, 0}, {1, 1, 1}, na);
    const Rational x = *rc::gen::arbitrary<bool>() ? Rational(1) : near(Rational(1)), y = near(Rational(*rc::gen::inRange(-1, 2))), z = near(ratio(*rc::gen::inRange(-2, 3), 2));
    Rational w = near(Rational(1));
    if (sgn(w) <= 0) w = 1;  // a valid (outward, nondegenerate) box
    const Mesh b0 = grid_box_mesh({x, y, z}, {x + w, y + 1, z + ratio(1, 2)}, nb);
    Matrix3 r = quaternion_to_matrix(1, 0, 0, 0);
    if (*rc::gen::arbitrary<bool>())
      r = quaternion_to_matrix(*rc::gen::inRange(1, 5), *rc::gen::inRange(-3, 4), *rc::gen::inRange(-3, 4), *rc::gen::inRange(-3, 4));
    const Point3 t{Rational(*rc::gen::inRange(-1000, 1000) / 7.0), ratio(*rc::gen::inRange(-9, 10), 3), 0};
    const Mesh a = transformed(a0, r, t), b = transformed(b0, r, t);
    const PairRelation want = corefinement_relation(a, b);
    RC_TAG(to_string(want));
    RC_ASSERT(classify_pair(a, b).relation == want);
    RC_ASSERT(pair_relation(a, b) == want);
    const detail3d::FilterMesh fa = detail3d::filter_mesh(a), fb = detail3d::filter_mesh(b);
    if (auto p = detail3d::separating_plane(a, fa, b, fb)) {
      RC_TAG("plane");
      RC_ASSERT(want != PairRelation::overlap);
      RC_ASSERT(detail3d::meet_on_plane(a, fa, b, fb, *p) == (want == PairRelation::touching));
    }
  });
}
