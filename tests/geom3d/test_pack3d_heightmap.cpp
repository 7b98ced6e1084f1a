// pack3d heightmap (issue #11 §2.1): exact profiles against hand values, the void under an overhang,
// a sampled-mode overlap derived by hand, and the property "every packed scene certifies feasible"
// (certify3d: exact corefinement, independent of the packer's column model).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <map>
#include <set>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_heightmap.hpp"
#include "packoracle/settle_json.hpp"
#include "tests/test_support.hpp"
#include "tests/geom3d/box_mesh.hpp"

using namespace packoracle;
using packoracle::test::Q;

namespace {

std::string q(const Rational& x) { return to_string(x); }


// tetrahedron o, o + (s,0,0), o + (0,s,0), o + (0,0,s)
Mesh tetra_mesh(const Point3& o, const Rational& s) {
  Mesh m;
  m.vertices = {o, {o.x + s, o.y, o.z}, {o.x, o.y + s, o.z}, {o.x, o.y, o.z + s}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// prism of the simple polygon P (CCW in the (x, z) plane) over y ∈ [y0, y1]; `cap`: a CCW
// triangulation of P (default: the fan from vertex 0)
Mesh xz_prism(const std::vector<std::pair<Rational, Rational>>& P, const Rational& y0, const Rational& y1,
              std::vector<std::array<std::uint32_t, 3>> cap = {}) {
  Mesh m;
  const auto n = static_cast<std::uint32_t>(P.size());
  for (const auto& [x, z] : P) m.vertices.push_back({x, y0, z});
  for (const auto& [x, z] : P) m.vertices.push_back({x, y1, z});
  if (cap.empty())
    for (std::uint32_t k = 1; k + 1 < n; ++k) cap.push_back({0, k, k + 1});
  for (const auto& t : cap) {
    m.faces.push_back(t);                              // y0 cap (normal −y)
    m.faces.push_back({n + t[0], n + t[2], n + t[1]});  // y1 cap
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t a0 = k, b0 = (k + 1) % n, a1 = a0 + n, b1 = b0 + n;
    m.faces.push_back({a0, b1, b0});
    m.faces.push_back({a0, a1, b1});
  }
  return m;
}

Pose identity() { return packer_orientations(AxisTurns::identity, {}).at(0); }
Pose quaternion_pose(long w, long x, long y, long z) {
  return packer_orientations(AxisTurns::identity, {{Rational(w), Rational(x), Rational(y), Rational(z)}}).at(1);
}

std::map<std::pair<long, long>, std::pair<std::string, std::string>> cells_of(const OrientedProfile& p) {
  std::map<std::pair<long, long>, std::pair<std::string, std::string>> out;
  for (const ProfileCell& c : p.cells) out[{c.i, c.j}] = {q(c.bottom), q(c.top)};
  return out;
}


Box3 B(const char* x0, const char* y0, const char* z0, const char* x1, const char* y1, const char* z1) {
  return {{Q(x0), Q(y0), Q(z0)}, {Q(x1), Q(y1), Q(z1)}};
}

}  // namespace

TEST_CASE("pack3d heightmap: exact profile of a cube (hand values)", "[pack3d]") {
  const OrientedProfile p = oriented_profile(test::box_mesh({1, 2, 3}, {2, 3, 4}), identity(), Q("1/2"), ProfileModel::exact);
  CHECK(q(p.shift.x) == "-1");
  CHECK(q(p.shift.y) == "-2");
  const auto c = cells_of(p);
  REQUIRE(c.size() == 4);
  for (long i = 0; i < 2; ++i)
    for (long j = 0; j < 2; ++j) CHECK(c.at({i, j}) == std::make_pair(std::string("3"), std::string("4")));
}

TEST_CASE("pack3d heightmap: exact profile of a tetrahedron (hand values)", "[pack3d]") {
  // z = 4 − x − y over the closed cell [i, i+1] × [j, j+1] is largest at its corner (i, j): T = 4 − i − j;
  // the cells with i + j = 4 meet the solid in the single point (i, j, 0)
  const auto c = cells_of(oriented_profile(tetra_mesh({0, 0, 0}, 4), identity(), 1, ProfileModel::exact));
  CHECK(c.size() == 13);
  for (long i = 0; i < 4; ++i)
    for (long j = 0; i + j <= 4 && j < 4; ++j) CHECK(c.at({i, j}) == std::make_pair(std::string("0"), q(Rational(4 - i - j))));
}

TEST_CASE("pack3d heightmap: exact profile of a cube rotated about x (hand values)", "[pack3d]") {
  // q = (3, 1, 0, 0): y' = 4/5 y − 3/5 z, z' = 3/5 y + 4/5 z. The yz square becomes, after the shift
  // y += 3/5, A (3/5, 0), B (7/5, 3/5), C (4/5, 7/5), D (0, 4/5). Lower boundary D-A-B, upper D-C-B.
  // Over y ∈ [0, 1/2]: min at y = 1/2 on DA (4/5 − 2/3 = 2/15), max at y = 1/2 on DC (4/5 + 3/8);
  // [1/2, 1]: A (0) and C (7/5); [1, 3/2]: at y = 1 on AB (3/4 · 2/5) and on CB (7/5 − 4/3 · 1/5).
  const auto c = cells_of(oriented_profile(test::box_mesh({0, 0, 0}, {1, 1, 1}), quaternion_pose(3, 1, 0, 0), Q("1/2"), ProfileModel::exact));
  CHECK(c.size() == 6);
  for (long i = 0; i < 2; ++i) {
    CHECK(c.at({i, 0}) == std::make_pair(std::string("2/15"), std::string("47/40")));
    CHECK(c.at({i, 1}) == std::make_pair(std::string("0"), std::string("7/5")));
    CHECK(c.at({i, 2}) == std::make_pair(std::string("3/10"), std::string("17/15")));
  }
}

TEST_CASE("pack3d heightmap: exact profile of a non-convex staircase (closed cells)", "[pack3d]") {
  // L in (x, z): [0,2]×[0,1] ∪ [0,1]×[0,2], y ∈ [0,1]. At pitch 1/2 the closed cell [1, 3/2] contains
  // the riser x = 1, so its top is 2, not 1; [3/2, 2] has top 1.
  const Mesh L = xz_prism({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0, 1);
  const auto c = cells_of(oriented_profile(L, identity(), Q("1/2"), ProfileModel::exact));
  CHECK(c.size() == 8);
  for (long j = 0; j < 2; ++j) {
    CHECK(c.at({0, j}).second == "2");
    CHECK(c.at({1, j}).second == "2");
    CHECK(c.at({2, j}).second == "2");
    CHECK(c.at({3, j}).second == "1");
    for (long i = 0; i < 4; ++i) CHECK(c.at({i, j}).first == "0");
  }
}

TEST_CASE("pack3d heightmap: a void under an overhang is filled only by the interval model", "[pack3d]") {
  // Arch in (x, z): [0,5]×[0,2] minus the void [1,4]×[0,1], y ∈ [0,1]; container [0,5]×[0,1]×[0,2]
  // (tight). At pitch 1 the closed cell [2,3] lies strictly inside the span: the arch occupies [1, 2]
  // there. A unit cube fits at anchor (2, 0), z = 0, touching the arch. The skyline rest height
  // max_m [H(a+m) − B°(m)] is 2 − 0 = 2 in every column, so a top-only heightmap finds no room (the
  // lid is at 2); the interval model reuses the void.
  const Mesh arch = xz_prism({{0, 0}, {1, 0}, {1, 1}, {4, 1}, {4, 0}, {5, 0}, {5, 2}, {0, 2}}, 0, 1,
                             {{0, 1, 2}, {0, 2, 7}, {2, 3, 7}, {3, 6, 7}, {3, 4, 5}, {3, 5, 6}});
  const Scene s = test::stones_scene(B("0", "0", "0", "5", "1", "2"), {arch, test::box_mesh({0, 0, 0}, {1, 1, 1})});
  HeightmapPackOptions o;
  o.pitch = 1;
  const HeightmapPackResult r = pack3d_heightmap(s, o);
  REQUIRE(r.placed.size() == 2);
  CHECK(r.unplaced.empty());
  CHECK(r.placed[0].stone == 0);
  CHECK(r.placed[1].stone == 1);
  CHECK(r.placed[1].ax == 2);
  CHECK(r.placed[1].ay == 0);
  CHECK(q(r.placed[1].z) == "0");
  CHECK(r.placed[1].in_void);
  CHECK(r.placed[1].candidates == 1);  // the only anchor whose slabs fit
  const Certify3dReport c = certify3d(r.scene);
  CHECK(c.feasible);
  CHECK(c.counts.touching_pairs == 1);
  REQUIRE(c.metrics.rho_honest);
  CHECK(q(*c.metrics.rho_honest) == "4/5");  // (7 + 1) / (5 · 1 · 2)
}

TEST_CASE("pack3d heightmap: lowest_fit lifts over the stored intervals", "[pack3d]") {
  ColumnIntervals cols(1, 1, 0);
  cols.insert(0, 0, 0, 1);
  cols.insert(0, 0, 3, 4);
  cols.insert(0, 0, 1, 2);  // merges with [0, 1]
  REQUIRE(cols.intervals(0, 0).size() == 2);
  CHECK(q(cols.intervals(0, 0)[0].second) == "2");
  OrientedProfile p;
  p.cells = {{0, 0, 0, 1}};
  CHECK(q(lowest_fit(cols, p, 0, 0, 0)) == "2");  // [2, 3] fits the gap exactly
  p.cells = {{0, 0, 0, Q("3/2")}};
  CHECK(q(lowest_fit(cols, p, 0, 0, 0)) == "4");  // too tall for the gap: on top
  CHECK(q(cols.top(0, 0)) == "4");
}

TEST_CASE("pack3d heightmap: --sampled overlaps where the exact profile does not (hand-derived)", "[pack3d]") {
  // Tetrahedron z = 4 − x − y (fills the 4×4 floor, anchor (0,0)), then a 3×3×1 slab; lid at 4.
  // Sampled tops (vertices, centroids, cell centres): cell (1,1) 4/3 (centroid of the slanted face;
  // true 2), cells (1,2), (2,1) 0 (true 1), cells (2,2), (1,3), (3,1) no sample. Anchor (0,0) needs z = 4
  // (over the lid). At (1,1) the sampled rest height is 4/3 and the raise Σ (7/3 − H) = 21 − 4/3; at
  // (1,0) it is z = 2, Σ (3 − H) = 27 − 13/3: (1,1) wins. The slab [1,4]²×[4/3,7/3] then cuts the
  // simplex x', y', z' ≥ 0, x' + y' + z' ≤ 2/3: overlap volume (2/3)³/6 = 4/81.
  // Exact: (1,1) has T = 2, 1, 1 → z = 2, raise 27 − 4 = 23 < 26 at (1,0): no overlap.
  const Scene s = test::stones_scene(B("0", "0", "0", "4", "4", "4"), {tetra_mesh({0, 0, 0}, 4), test::box_mesh({0, 0, 0}, {3, 3, 1})});
  HeightmapPackOptions o;
  o.pitch = 1;
  o.profile = ProfileModel::sampled;
  const HeightmapPackResult rs = pack3d_heightmap(s, o);
  REQUIRE(rs.placed.size() == 2);
  CHECK(rs.placed[1].ax == 1);
  CHECK(rs.placed[1].ay == 1);
  CHECK(q(rs.placed[1].z) == "4/3");
  const Certify3dReport cs = certify3d(rs.scene);
  CHECK_FALSE(cs.feasible);
  REQUIRE(cs.pairs.size() == 1);
  CHECK(cs.pairs[0].relation == PairRelation::overlap);
  CHECK(q(cs.pairs[0].intersection_volume) == "4/81");

  o.profile = ProfileModel::exact;
  const HeightmapPackResult re = pack3d_heightmap(s, o);
  REQUIRE(re.placed.size() == 2);
  CHECK(re.placed[1].ax + re.placed[1].ay == 1 + 1);
  CHECK(q(re.placed[1].z) == "2");
  CHECK(certify3d(re.scene).feasible);
}

TEST_CASE("pack3d heightmap: no room is reported, seed only breaks ties", "[pack3d]") {
  const Scene s = test::stones_scene(B("0", "0", "0", "2", "2", "1"),
                             {test::box_mesh({0, 0, 0}, {1, 1, 1}), test::box_mesh({0, 0, 0}, {1, 1, 1}), test::box_mesh({0, 0, 0}, {1, 1, 1}),
                              test::box_mesh({0, 0, 0}, {1, 1, 1}), test::box_mesh({0, 0, 0}, {1, 1, 1})});
  HeightmapPackOptions o;
  o.pitch = 1;
  o.w_c = 0;  // every anchor ties: the seed decides
  std::set<std::pair<long, long>> firsts;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    o.seed = seed;
    const HeightmapPackResult r = pack3d_heightmap(s, o);
    CHECK(r.placed.size() == 4);
    CHECK(r.unplaced == std::vector<std::size_t>{4});
    CHECK(certify3d(r.scene).feasible);
    firsts.insert({r.placed[0].ax, r.placed[0].ay});
  }
  CHECK(firsts.size() > 1);
  o.max_candidates = 1;  // the first feasible anchor in scan order (a_y, a_x) only
  const HeightmapPackResult r1 = pack3d_heightmap(s, o);
  CHECK(r1.placed[0].ax == 0);
  CHECK(r1.placed[0].ay == 0);
  CHECK(r1.placed[1].ax == 1);
  CHECK(r1.placed[1].ay == 0);
}

TEST_CASE("pack3d heightmap: invalid options and containers are typed errors", "[pack3d]") {
  Scene s = test::stones_scene(B("0", "0", "0", "2", "2", "1"), {test::box_mesh({0, 0, 0}, {1, 1, 1})});
  HeightmapPackOptions o;
  o.pitch = 0;
  CHECK_THROWS_AS(pack3d_heightmap(s, o), Error);
  o.pitch = 1;
  o.w_h = -1;
  CHECK_THROWS_AS(pack3d_heightmap(s, o), Error);
  o.w_h = 1;
  s.container_kind = Scene::ContainerKind::mesh;
  CHECK_THROWS_AS(pack3d_heightmap(s, o), Error);
}

namespace {

// small random solids with rational non-integer coordinates: boxes and corner tetrahedra, sometimes
// rotated by a random axis turn or a rational quaternion
rc::Gen<Rational> small_rational() {
  return rc::gen::map(rc::gen::pair(rc::gen::inRange(1, 9), rc::gen::element(1, 2, 3, 7, 10, 16)),
                      [](const std::pair<int, int>& p) {
                        Rational r(p.first, p.second * 4);
                        r.canonicalize();
                        return r;
                      });
}

Mesh random_solid() {
  const bool tetra = *rc::gen::arbitrary<bool>();
  const Rational x = *small_rational(), y = *small_rational(), z = *small_rational();
  const Point3 o{*small_rational() - 1, *small_rational(), *small_rational() + Rational(1, 3)};
  if (tetra) return tetra_mesh(o, x);
  return test::box_mesh(o, {o.x + x, o.y + y, o.z + z});
}

}  // namespace

TEST_CASE("pack3d heightmap: every packed scene certifies feasible; reruns are identical", "[pack3d][property]") {
  rc::prop("exact packing certifies", [] {
    const int n = *rc::gen::inRange(2, 5);
    std::vector<Mesh> ms;
    for (int k = 0; k < n; ++k) ms.push_back(random_solid());
    const Rational side = *rc::gen::element(Rational(2), Rational(5, 2), Rational(7, 3));
    const Scene s = test::stones_scene({{Rational(-1, 7), Rational(1, 9), 0}, {side, side + Rational(1, 9), side * 2}}, ms);
    HeightmapPackOptions o;
    o.pitch = *rc::gen::element(Rational(1, 2), Rational(1, 3), Rational(2, 5));
    o.turns = *rc::gen::element(AxisTurns::identity, AxisTurns::z);
    if (*rc::gen::arbitrary<bool>()) o.quaternions.push_back({3, 1, 0, 0});
    o.seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
    o.w_c = *rc::gen::element(Rational(0), Rational(1, 100), Rational(3));
    const HeightmapPackResult r = pack3d_heightmap(s, o);
    RC_ASSERT(r.placed.size() + r.unplaced.size() == ms.size());
    RC_CLASSIFY(r.placed.size() >= 2, "two or more placed");
    RC_CLASSIFY(std::any_of(r.placed.begin(), r.placed.end(), [](const HeightmapPlacement& p) { return p.in_void; }), "a void filled");
    const Certify3dReport c = certify3d(r.scene);
    RC_ASSERT(c.feasible);
    RC_ASSERT(c.counts.overlapping_pairs == 0u);
    const HeightmapPackResult r2 = pack3d_heightmap(s, o);
    RC_ASSERT(dump(scene_document(r.scene)) == dump(scene_document(r2.scene)));
  });
}
