// certify3d: pair relations, exact intersection volumes, witnesses, drop distances, metrics
// (issue #4 part B; docs/certify3d.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "packoracle/certify3d_json.hpp"
#include "packoracle/scene3d_json.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::data_root;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {
Certify3dReport run(const std::string& name, unsigned jobs = 1) {
  return certify3d(read_scene(fixture("scene3d/" + name)), Certify3dOptions{jobs});
}
Mesh shifted(const Mesh& m, const Rational& dx, const Rational& dy, const Rational& dz) {
  Mesh out = m;
  for (Point3& v : out.vertices) v.x += dx, v.y += dy, v.z += dz;
  return out;
}
Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& a, const Point3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// Test oracle independent of CGAL (issue #14): exact ray parity from p along r = (1, a, b) for a
// few rational (a, b); a ray through an edge or vertex, or in a face's plane, is discarded and the
// next direction tried. +1 strictly inside, 0 on the surface, −1 outside.
int parity_side(const Mesh& m, const Point3& p) {
  for (int k = 0; k < 16; ++k) {
    const Point3 r{Rational(1), Rational(3 + 7 * k, 11 + k), Rational(5 + 13 * k, 17 + 3 * k)};
    bool degenerate = false;
    int crossings = 0;
    for (const auto& f : m.faces) {
      const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
      const Point3 e1 = sub(b, a), e2 = sub(c, a), n = cross(e1, e2);
      const Rational off = dot(n, sub(p, a));
      if (sgn(off) == 0) {  // p in the face's plane: on the face iff inside the closed triangle
        const int s0 = sgn(dot(n, cross(sub(b, a), sub(p, a)))), s1 = sgn(dot(n, cross(sub(c, b), sub(p, b)))),
                  s2 = sgn(dot(n, cross(sub(a, c), sub(p, c))));
        if (s0 >= 0 && s1 >= 0 && s2 >= 0) return 0;
      }
      const Rational den = dot(n, r);
      if (sgn(den) == 0) {
        if (sgn(off) == 0) degenerate = true;
        continue;
      }
      const Rational t = -off / den;  // p + t r is in the plane
      if (sgn(t) <= 0) continue;
      const Point3 x{p.x + t * r.x, p.y + t * r.y, p.z + t * r.z};
      const int s0 = sgn(dot(n, cross(sub(b, a), sub(x, a)))), s1 = sgn(dot(n, cross(sub(c, b), sub(x, b)))),
                s2 = sgn(dot(n, cross(sub(a, c), sub(x, c))));
      if (s0 > 0 && s1 > 0 && s2 > 0) ++crossings;
      else if (s0 >= 0 && s1 >= 0 && s2 >= 0) degenerate = true;  // through an edge or vertex
    }
    if (!degenerate) return crossings % 2 ? 1 : -1;
  }
  FAIL("parity_side: every ray direction was degenerate");
  return 0;
}
bool strictly_inside_both(const Point3& p, const Mesh& a, const Mesh& b) {
  return parity_side(a, p) > 0 && parity_side(b, p) > 0;
}
Mesh geom(const std::string& name) { return read_mesh(fixture("geom3d/" + name)); }
}  // namespace

TEST_CASE("certify3d: two unit cubes face to face are touching, not overlapping", "[certify3d]") {
  const Certify3dReport r = run("touching.json");
  CHECK(r.feasible);
  REQUIRE(r.pairs.size() == 1);
  CHECK(r.pairs[0].relation == PairRelation::touching);
  CHECK(r.pairs[0].intersection_volume == 0);
  CHECK_FALSE(r.pairs[0].witness);
  for (const StoneResult& s : r.stones) {
    CHECK(s.mesh_valid);
    CHECK(s.inside);
    CHECK(to_string(s.volume) == "1");
    REQUIRE(s.drop_distance);
    CHECK(*s.drop_distance == 0);
    CHECK(s.drop_event == DropEvent::floor);  // resting on the floor
  }
  CHECK(to_string(*r.metrics.rho_honest) == "1");
  CHECK(to_string(*r.metrics.rho_container) == "1");
}

TEST_CASE("certify3d: cubes overlapping by 1/3 — exact volume and witness", "[certify3d]") {
  const Scene s = read_scene(fixture("scene3d/overlap.json"));
  const Certify3dReport r = certify3d(s);
  CHECK_FALSE(r.feasible);
  REQUIRE(r.pairs.size() == 1);
  const PairResult& p = r.pairs[0];
  CHECK(p.relation == PairRelation::overlap);
  CHECK(to_string(p.intersection_volume) == "1/3");
  REQUIRE(p.witness);
  // strictly inside [2/3,1] x [0,1] x [0,1], checked by plain comparisons (independent of CGAL)
  CHECK(p.witness->x > Q("2/3"));
  CHECK(p.witness->x < 1);
  CHECK(p.witness->y > 0);
  CHECK(p.witness->y < 1);
  CHECK(p.witness->z > 0);
  CHECK(p.witness->z < 1);
  CHECK(strictly_inside_both(*p.witness, s.stones[0].placed, s.stones[1].placed));
  CHECK(r.stones[0].drop_event == DropEvent::overlap);
  CHECK(*r.stones[0].drop_distance == 0);
  // the other order and other shifts: vol = 1 − shift (cross-check of the corefinement path)
  const Mesh& cube = s.stones[0].placed;
  for (const char* sh : {"1/7", "1/2", "99/100", "0"}) {
    const PairResult q = classify_pair(shifted(cube, Q(sh), 0, 0), cube);
    CHECK(q.intersection_volume == 1 - Q(sh));
    CHECK(q.relation == PairRelation::overlap);
    REQUIRE(q.witness);
    CHECK(strictly_inside_both(*q.witness, cube, shifted(cube, Q(sh), 0, 0)));
  }
  // diagonal shift (1/3, 1/4, 1/5): (2/3)(3/4)(4/5) = 2/5
  CHECK(classify_pair(cube, shifted(cube, Q("1/3"), Q("1/4"), Q("1/5"))).intersection_volume == Q("2/5"));
  // corner and edge contact: touching; a gap: separate
  CHECK(classify_pair(cube, shifted(cube, 1, 1, 1)).relation == PairRelation::touching);
  CHECK(classify_pair(cube, shifted(cube, 1, 1, 0)).relation == PairRelation::touching);
  CHECK(classify_pair(cube, shifted(cube, Q("1/2"), Q("1/2"), 1)).relation == PairRelation::touching);
  CHECK(classify_pair(cube, shifted(cube, Q("1001/1000"), 0, 0)).relation == PairRelation::separate);
}

TEST_CASE("certify3d: cube against itself rotated by atan(3/4) about its axis — octagon prism 5/6", "[certify3d]") {
  // q = (3,0,0,1): cos = 4/5, sin = 3/5 about z, centred at (1/2,1/2,0). Each square side is cut as
  // a + c + b = 1 with b = 3a/4, c = 5a/4 → a = 1/3, b = 1/4: area 1 − 4·(1/24) = 5/6.
  const Mesh cube = read_mesh(fixture("scene3d/cube.off"));
  Pose p;
  p.kind = Pose::Kind::quaternion;
  p.rotation = quaternion_to_matrix(Q("3"), Q("0"), Q("0"), Q("1"));
  const Rational h = Q("1/2");
  p.translation = {h - (p.rotation[0][0] * h + p.rotation[0][1] * h), h - (p.rotation[1][0] * h + p.rotation[1][1] * h), 0};
  assess_rigidity(p);
  REQUIRE(p.rigid);
  const Mesh rot = posed(cube, p);
  const PairResult r = classify_pair(cube, rot);
  CHECK(r.relation == PairRelation::overlap);
  CHECK(to_string(r.intersection_volume) == "5/6");
  CHECK(to_string(classify_pair(rot, cube).intersection_volume) == "5/6");
  const auto boolean = detail3d::intersection_volume_boolean(cube, rot);
  REQUIRE(boolean);
  CHECK(to_string(*boolean) == "5/6");
  REQUIRE(r.witness);
  CHECK(strictly_inside_both(*r.witness, cube, rot));
  // lifted by 3 and dropped: it lands on the cube's top face (coplanar contact), t = 2
  const auto d = drop_against(shifted(rot, 0, 0, 3), cube);
  REQUIRE(d);
  CHECK(to_string(d->t) == "2");
}

TEST_CASE("certify3d: a cube nested in a bigger solid overlaps by its own volume", "[certify3d]") {
  const Mesh big = read_mesh(fixture("scene3d/container_cube.off"));
  const Mesh cube = read_mesh(fixture("scene3d/cube.off"));
  const PairResult p = classify_pair(cube, big);
  CHECK(p.relation == PairRelation::overlap);
  CHECK(p.intersection_volume == 1);
  REQUIRE(p.witness);
  CHECK(strictly_inside_both(*p.witness, cube, big));
}

// ---- issue #14 item 2: solids whose surfaces do not meet, several shells ----------------------
TEST_CASE("certify3d: shells decided one by one when the surfaces do not meet", "[certify3d][multishell]") {
  // [0,4]^3 − cavity [1,3]^3 + island [3/2,5/2]^3 (volume 57); the probe [5/4,11/4]^3 sits in the
  // cavity around the island: probe ∩ solid = the island, volume 1 (hand-derived).
  const Mesh hollow = geom("cavity_island.obj"), probe = geom("probe_in_cavity.obj");
  REQUIRE(check_mesh(hollow).valid);
  CHECK(to_string(mesh_volume(hollow)) == "57");
  for (const auto& [a, b] : {std::make_pair(&hollow, &probe), std::make_pair(&probe, &hollow)}) {
    const PairResult p = classify_pair(*a, *b);
    CHECK(p.relation == PairRelation::overlap);
    CHECK(to_string(p.intersection_volume) == "1");
    REQUIRE(p.witness);
    CHECK(strictly_inside_both(*p.witness, hollow, probe));
  }
  // the island alone (a unit cube in the cavity) is separate from the hollow cube [0,4]^3 − [1,3]^3
  Mesh shell2 = hollow;
  shell2.faces.resize(24);
  const Mesh island = shifted(read_mesh(fixture("scene3d/cube.off")), Q("3/2"), Q("3/2"), Q("3/2"));
  const PairResult s = classify_pair(shell2, island);
  CHECK(s.relation == PairRelation::separate);
  CHECK(s.intersection_volume == 0);
  CHECK(classify_pair(island, shell2).relation == PairRelation::separate);
}

TEST_CASE("certify3d: a probe around one of two components overlaps by that component", "[certify3d][multishell]") {
  // two components: the probe contains only the second cube of two_cubes_apart.obj → volume 1
  const Mesh two = geom("two_cubes_apart.obj"), probe2 = geom("probe_second_cube.obj");
  CHECK(to_string(classify_pair(two, probe2).intersection_volume) == "1");
  CHECK(to_string(classify_pair(probe2, two).intersection_volume) == "1");
}

TEST_CASE("certify3d: an unused first vertex inside the other solid does not make an overlap", "[certify3d][multishell]") {
  // the first vertex of this cube is unused and lies inside the probe: still separate
  const Mesh lone = geom("cube_unused_first.obj"), far = geom("probe_far.obj");
  CHECK(classify_pair(lone, far).relation == PairRelation::separate);
  CHECK(classify_pair(far, lone).relation == PairRelation::separate);
}

TEST_CASE("certify3d: a two-component stone with one component outside a mesh container is outside",
          "[certify3d][multishell]") {
  // container [-1,3]^3; stone = unit cubes at x ∈ [3/2,5/2] (inside) and [7/2,9/2] (outside)
  const Certify3dReport r = run("two_components_container.json");
  REQUIRE(r.stones.size() == 1);
  CHECK(r.stones[0].mesh_valid);
  CHECK(to_string(r.stones[0].volume) == "2");
  CHECK_FALSE(r.stones[0].inside);
  CHECK_FALSE(r.feasible);
}

// ---- issue #14 item 7: witness of a tiny overlap between finely gridded faces -------------------
TEST_CASE("certify3d: an overlap of 1e-30 between 8x8-gridded cubes has an exact witness", "[certify3d][witness]") {
  const Mesh a = geom("cube_grid8.obj");
  REQUIRE(check_mesh(a).valid);
  const Rational eps = Q("1e-30");
  const Mesh b = shifted(a, 1 - eps, Q("1/3"), Q("-1/5"));
  const PairResult p = classify_pair(a, b);
  CHECK(p.relation == PairRelation::overlap);
  CHECK(p.intersection_volume == eps * Q("2/3") * Q("4/5"));  // [1−ε,1] × [1/3,1] × [0,4/5]
  REQUIRE(p.witness);
  CHECK(p.witness->x > 1 - eps);  // plain comparisons: strictly inside the box of A ∩ B
  CHECK(p.witness->x < 1);
  CHECK(p.witness->y > Q("1/3"));
  CHECK(p.witness->y < 1);
  CHECK(p.witness->z > 0);
  CHECK(p.witness->z < Q("4/5"));
  // the same sliver nested: a thin slab strictly inside a gridded cube (surfaces do not meet)
  Mesh slab = read_mesh(fixture("scene3d/cube.off"));
  for (Point3& v : slab.vertices) v = {Q("1/4") + v.x * eps, Q("1/4") + v.y / 2, Q("1/4") + v.z / 2};
  const PairResult n = classify_pair(slab, a);
  CHECK(n.intersection_volume == eps / 4);
  REQUIRE(n.witness);
  CHECK(n.witness->x > Q("1/4"));
  CHECK(n.witness->x < Q("1/4") + eps);
}

TEST_CASE("certify3d: edge-edge first contact of two tetrahedra", "[certify3d]") {
  const Scene s = read_scene(fixture("scene3d/tetra_edge.json"));
  const Certify3dReport r = certify3d(s);
  CHECK(r.feasible);
  CHECK(r.pairs.empty());  // boxes 1/7 apart in z
  CHECK(to_string(r.stones[0].volume) == "2/3");
  CHECK(*r.stones[0].drop_distance == 0);
  CHECK(r.stones[0].drop_event == DropEvent::floor);
  REQUIRE(r.stones[1].drop_distance);
  CHECK(to_string(*r.stones[1].drop_distance) == "1/7");
  CHECK(r.stones[1].drop_event == DropEvent::edge_edge);
  CHECK(r.stones[1].drop_against == std::size_t(0));
  // cross-check with the corefinement classifier: touching at 1/7, overlapping just after
  const Mesh& lo = s.stones[0].placed;
  const Mesh& hi = s.stones[1].placed;
  CHECK(classify_pair(shifted(hi, 0, 0, -Q("1/7")), lo).relation == PairRelation::touching);
  CHECK(classify_pair(shifted(hi, 0, 0, -Q("1/7") - Q("1/1000000")), lo).relation == PairRelation::overlap);
  CHECK(classify_pair(shifted(hi, 0, 0, -Q("1/7") + Q("1/1000000")), lo).relation == PairRelation::separate);
  // metrics: H = 15/7, floor 4, Σvol 4/3, Σbbox 8, container 12
  CHECK(to_string(r.metrics.used_height) == "15/7");
  CHECK(to_string(*r.metrics.rho_honest) == "7/45");
  CHECK(to_string(*r.metrics.rho_bbox) == "14/15");
  CHECK(to_string(*r.metrics.rho_container) == "1/9");
}

TEST_CASE("certify3d: stacking, sliding contacts and the floor", "[certify3d]") {
  const Certify3dReport r = run("stack.json");
  CHECK(r.feasible);
  REQUIRE(r.stones.size() == 4);
  CHECK(*r.stones[0].drop_distance == 0);  // base rests on the floor
  CHECK(r.stones[0].drop_event == DropEvent::floor);
  CHECK(to_string(*r.stones[1].drop_distance) == "3/2");  // top lands on base (coplanar faces)
  CHECK(r.stones[1].drop_event == DropEvent::vertex_face);
  CHECK(r.stones[1].drop_against == std::size_t(0));
  // the slider touches base and far sideways: those contacts do not stop it
  CHECK(to_string(*r.stones[2].drop_distance) == "1/2");
  CHECK(r.stones[2].drop_event == DropEvent::floor);
  CHECK(to_string(*r.stones[3].drop_distance) == "1/4");
  CHECK(r.stones[3].drop_event == DropEvent::floor);
  REQUIRE(r.pairs.size() == 2);  // base–slider, slider–far
  for (const PairResult& p : r.pairs) CHECK(p.relation == PairRelation::touching);
  CHECK(to_string(*r.metrics.rho_honest) == "8/21");
  CHECK(to_string(*r.metrics.rho_bbox) == "8/21");
  CHECK(to_string(*r.metrics.rho_container) == "1/3");
}

TEST_CASE("certify3d: rotated by an exact quaternion, resting on a vertex", "[certify3d]") {
  const Certify3dReport r = run("quaternion.json");
  CHECK(r.feasible);
  CHECK(to_string(r.stones[0].volume) == "1");
  CHECK(*r.stones[0].drop_distance == 0);
  CHECK(r.stones[0].drop_event == DropEvent::floor);
}

TEST_CASE("certify3d: not_rigid matrix pose makes the verdict infeasible", "[certify3d]") {
  const Certify3dReport r = run("not_rigid.json");
  CHECK_FALSE(r.feasible);
  CHECK(r.stones[0].mesh_valid);
  CHECK_FALSE(r.stones[0].rigid);
  CHECK(r.stones[0].inside);
  const Rational c = Q("0.8660254");
  CHECK(r.stones[0].volume == c * c + Q("1/4"));
}

TEST_CASE("certify3d: mesh container — containment with wall contact and drop to its floor", "[certify3d]") {
  const Certify3dReport r = run("mesh_container.json");
  CHECK_FALSE(r.feasible);
  CHECK(r.stones[0].inside);  // touches two walls
  CHECK_FALSE(r.stones[1].inside);
  REQUIRE(r.stones[0].drop_distance);
  CHECK(to_string(*r.stones[0].drop_distance) == "2");
  CHECK(r.stones[0].drop_event == DropEvent::vertex_face);
  CHECK(r.stones[0].drop_against_container);
  CHECK(r.stones[1].drop_event == DropEvent::overlap);
  CHECK(to_string(r.metrics.used_height) == "3");
  CHECK(to_string(*r.metrics.rho_honest) == "1/24");
  CHECK(to_string(*r.metrics.rho_container) == "1/32");
}

TEST_CASE("certify3d: output is byte-identical for --jobs 1, 2, 3", "[certify3d]") {
  for (const char* name : {"stack.json", "overlap.json", "tetra_edge.json"}) {
    const Scene s = read_scene(fixture(std::string("scene3d/") + name));
    const std::string one = dump(to_json(certify3d(s, {1}), s));
    CHECK(one == dump(to_json(certify3d(s, {2}), s)));
    CHECK(one == dump(to_json(certify3d(s, {3}), s)));
  }
}

// ---- corpus: ETH stones placed with known overlaps and separations ----------------------------

namespace {
std::string eth(const std::string& f) { return data_root() + "/eth1100_subset/" + f; }
Rational stats_volume(const std::string& file) {
  const Json stats = read_json_file(data_root() + "/eth1100_subset/mesh_stats.json");
  for (const auto& e : stats)
    if (e["file"] == file) return parse_exact(e["signed_volume_exact"].get<std::string>());
  throw std::runtime_error("no stats for " + file);
}
}  // namespace

TEST_CASE("certify3d corpus: ETH scene with a known overlap, separations and a stack", "[corpus][certify3d]") {
  if (!std::filesystem::exists(eth("0000.obj"))) {
    PACKORACLE_SKIP(eth("0000.obj") << " not found (set PACKORACLE_DATA)");
  }
  const Mesh m0 = read_mesh(eth("0000.obj")), m1 = read_mesh(eth("0068.obj"));
  const Box3 b0 = bounding_box(m0), b1 = bounding_box(m1);
  const Rational z0 = -b0.min.z, z1 = -b1.min.z;
  // 0204 stands 1/2 above 0068's top, same xy centre → it must land on 0068 (or the floor).
  const Mesh m2 = read_mesh(eth("0204.obj"));
  const Rational z2 = z1 + b1.max.z + Q("1/2") - bounding_box(m2).min.z;
  auto num = [](const Rational& x) { return "\"" + to_string(x) + "\""; };
  const std::string doc = R"({"container": {"box": {"min": [-2, -2, 0], "max": [40, 2, 10]}}, "stones": [)"
      R"({"id": "0000a", "mesh": ")" + eth("0000.obj") + R"(", "pose": {"translation": [0, 0, )" + num(z0) + R"(]}},)"
      R"({"id": "0000b", "mesh": ")" + eth("0000.obj") + R"(", "pose": {"translation": [0.01, 0, )" + num(z0) + R"(]}},)"
      R"({"id": "0068", "mesh": ")" + eth("0068.obj") + R"(", "pose": {"translation": [10, 0, )" + num(z1) + R"(]}},)"
      R"({"id": "0204", "mesh": ")" + eth("0204.obj") + R"(", "pose": {"translation": [10, 0, )" + num(z2) + R"(]}},)"
      R"({"id": "0136q", "mesh": ")" + eth("0136.obj") + R"(", "pose": {"quaternion": [3, 1, 2, 1], "translation": [20, 0, 5]}},)"
      R"({"id": "0136", "mesh": ")" + eth("0136.obj") + R"(", "pose": {"translation": [30, 0, 5]}}]})";
  const Scene s = read_scene_json(parse_json_exact(doc, "eth scene"), "");
  CHECK(s.meshes.size() == 4);
  const Certify3dReport r = certify3d(s, {2});
  CHECK_FALSE(r.feasible);
  // exact volumes equal mesh_stats.json, also after the rational rotation
  CHECK(r.stones[0].volume == stats_volume("0000.obj"));
  CHECK(r.stones[1].volume == stats_volume("0000.obj"));
  CHECK(r.stones[2].volume == stats_volume("0068.obj"));
  CHECK(r.stones[3].volume == stats_volume("0204.obj"));
  CHECK(r.stones[4].volume == stats_volume("0136.obj"));
  CHECK(r.stones[5].volume == stats_volume("0136.obj"));
  for (const StoneResult& st : r.stones) {
    CHECK(st.mesh_valid);
    CHECK(st.inside);
  }
  // only the shifted copies have meeting boxes: one overlapping pair, everything else separate
  REQUIRE(r.pairs.size() == 1);
  const PairResult& p = r.pairs[0];
  CHECK(p.relation == PairRelation::overlap);
  CHECK(p.intersection_volume > 0);
  CHECK(p.intersection_volume < r.stones[0].volume);
  REQUIRE(p.witness);
  CHECK(strictly_inside_both(*p.witness, s.stones[0].placed, s.stones[1].placed));
  // second exact method: CGAL corefine_and_compute_intersection + exact signed volume
  const auto boolean = detail3d::intersection_volume_boolean(s.stones[0].placed, s.stones[1].placed);
  REQUIRE(boolean);
  CHECK(*boolean == p.intersection_volume);
  // symmetric, and an identical copy overlaps by exactly its own volume
  CHECK(classify_pair(s.stones[1].placed, s.stones[0].placed).intersection_volume == p.intersection_volume);
  CHECK(classify_pair(s.stones[0].placed, s.stones[0].placed).intersection_volume == r.stones[0].volume);
  CHECK(classify_pair(s.stones[0].placed, s.stones[2].placed).relation == PairRelation::separate);
  // the stacked stone: drop distance cross-checked against the corefinement classifier
  const StoneResult& top = r.stones[3];
  REQUIRE(top.drop_distance);
  CHECK(*top.drop_distance >= Q("1/2"));
  CHECK(top.drop_event != DropEvent::none);
  CHECK(top.drop_event != DropEvent::overlap);
  if (top.drop_against == std::size_t(2)) {
    const Mesh& lo = s.stones[2].placed;
    const Mesh& hi = s.stones[3].placed;
    const Rational t = *top.drop_distance;
    CHECK(classify_pair(shifted(hi, 0, 0, -t), lo).relation == PairRelation::touching);
    CHECK(classify_pair(shifted(hi, 0, 0, -t - Q("1/1000")), lo).relation == PairRelation::overlap);
    CHECK(classify_pair(shifted(hi, 0, 0, -t + Q("1/1000")), lo).relation == PairRelation::separate);
  } else {
    CHECK(top.drop_event == DropEvent::floor);
  }
  // resting on the floor exactly (translation = −min z)
  CHECK(*r.stones[0].drop_distance == 0);
  CHECK(r.stones[2].drop_event == DropEvent::floor);
  // jobs determinism on the corpus scene
  CHECK(dump(to_json(r, s)) == dump(to_json(certify3d(s, {1}), s)));
}

// ---- issue #14 item 3: vertices referenced by no face are not part of the solid -------------------
TEST_CASE("certify3d corpus: stone_066's unused vertices do not stop a drop onto a thin post", "[corpus][certify3d]") {
  const std::string f = data_root() + "/stones3d/edge_cases/epfl_ex19_stone_066_unused_vertices.obj";
  if (!std::filesystem::exists(f)) {
    WARN("skipped: " << f << " not found (set PACKORACLE_DATA)");
    return;
  }
  const Mesh stone = read_mesh(f);
  REQUIRE(check_mesh(stone).valid);
  // Unused vertex 76 (56.1363, 27.2185, 20.7766) lies 0.0589 below the stone's bottom surface
  // (≈ 20.8355 over that xy, float estimate). A 2/1000-wide post under it, its top 1/100 below it:
  // the stone falls ≈ 0.069 before it touches the post (the old code stopped at the unused vertex: 1/100).
  const Point3 u = stone.vertices[76];
  REQUIRE(to_string(u.z) == "103883/5000");
  const Rational d = Q("1/1000"), top = u.z - Q("1/100");
  Mesh post = read_mesh(fixture("scene3d/cube.off"));
  for (Point3& v : post.vertices) v = {u.x - d + 2 * d * v.x, u.y - d + 2 * d * v.y, 17 + (top - 17) * v.z};
  const auto h = drop_against(stone, post);
  REQUIRE(h);
  CHECK(h->t > Q("0.06"));
  CHECK(h->t < Q("0.08"));
  // independent check by the corefinement classifier: touching at t, overlap just after, apart before
  CHECK(classify_pair(shifted(stone, 0, 0, -h->t), post).relation == PairRelation::touching);
  CHECK(classify_pair(shifted(stone, 0, 0, -h->t - Q("1/1000000")), post).relation == PairRelation::overlap);
  CHECK(classify_pair(shifted(stone, 0, 0, -h->t + Q("1/1000000")), post).relation == PairRelation::separate);
}

// ---- properties (fixed seed via RC_PARAMS) -------------------------------------------------------
#include <rapidcheck/catch.h>

namespace {
Rational R(long n, long d) {  // mpq_class(n, d) is not canonical by itself
  Rational r(n, d);
  r.canonicalize();
  return r;
}
}  // namespace

TEST_CASE("certify3d properties: corefinement volume of shifted cubes, exact drops", "[property][certify3d]") {
  const Mesh cube = read_mesh(fixture("scene3d/cube.off"));
  rc::prop("vol(C ∩ (C + s)) = Π (1 − |s_i|) and the witness is inside both", [&] {
    const int den = *rc::gen::inRange(2, 40);
    Rational s[3];
    for (auto& si : s) si = R(*rc::gen::inRange(-den + 1, den), den);
    const Mesh moved = shifted(cube, s[0], s[1], s[2]);
    const PairResult p = classify_pair(cube, moved);
    const Rational want = (1 - abs(s[0])) * (1 - abs(s[1])) * (1 - abs(s[2]));
    RC_ASSERT(p.intersection_volume == want);
    RC_ASSERT(p.relation == PairRelation::overlap);
    RC_ASSERT(p.witness.has_value());
    RC_ASSERT(strictly_inside_both(*p.witness, cube, moved));
  });
  rc::prop("a cube above another with an xy offset < 1 drops exactly by the gap", [&] {
    const int den = *rc::gen::inRange(2, 30);
    const Rational dx = R(*rc::gen::inRange(-den + 1, den), den), dy = R(*rc::gen::inRange(-den + 1, den), den);
    const Rational gap = R(*rc::gen::inRange(0, 3 * den), den);
    const Mesh top = shifted(cube, dx, dy, 1 + gap);
    const auto h = drop_against(top, cube);
    RC_ASSERT(h.has_value());
    RC_ASSERT(h->t == gap);
    RC_ASSERT(h->event == DropEvent::vertex_face);
  });
  rc::prop("a rational quaternion pose moves the cube rigidly (checked by Rodrigues and distances)", [&] {
    std::array<Rational, 4> q;
    for (auto& c : q) c = *rc::gen::inRange(-9, 10);
    RC_PRE(q[0] != 0 || q[1] != 0 || q[2] != 0 || q[3] != 0);
    Pose p;
    p.kind = Pose::Kind::quaternion;
    p.rotation = quaternion_to_matrix(q[0], q[1], q[2], q[3]);
    p.translation = {R(*rc::gen::inRange(-50, 50), 7), 0, R(1, 3)};
    // independent formula: R = I + (2w[v]× + 2[v]×²)/|q|² (Rodrigues form of the quaternion rotation)
    const Rational n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    const Rational &w = q[0], &x = q[1], &y = q[2], &z = q[3];
    const Rational K[3][3] = {{0, -z, y}, {z, 0, -x}, {-y, x, 0}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Rational k2 = 0;
        for (int k = 0; k < 3; ++k) k2 += K[i][k] * K[k][j];
        RC_ASSERT(p.rotation[i][j] == Rational(i == j ? 1 : 0) + (2 * w * K[i][j] + 2 * k2) / n);
      }
    // rigid: every pairwise squared distance of the cube's vertices is kept; volume stays 1
    const Mesh m = posed(cube, p);
    auto d2 = [](const Point3& a, const Point3& b) { return dot(sub(a, b), sub(a, b)); };
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (std::size_t j = i + 1; j < m.vertices.size(); ++j)
        RC_ASSERT(d2(m.vertices[i], m.vertices[j]) == d2(cube.vertices[i], cube.vertices[j]));
    RC_ASSERT(mesh_volume(m) == 1);
  });
}

TEST_CASE("certify3d corpus: an invalid stone is reported (typed error) and its pairs are unchecked",
          "[corpus][certify3d]") {
  const std::string e = data_root() + "/stones3d/edge_cases/";
  if (!std::filesystem::exists(e + "epfl_ex18_stone_153_open_selfintersecting.obj")) {
    PACKORACLE_SKIP(e << " not found (set PACKORACLE_DATA)");
  }
  const std::string doc = R"({"container": {"box": {"min": [-100, -100, -100], "max": [100, 100, 100]}}, "stones": [)"
      R"({"id": "open", "mesh": ")" + e + R"(epfl_ex18_stone_153_open_selfintersecting.obj"},)"
      R"({"id": "g2", "mesh": ")" + e + R"(epfl_ex18_stone_153_open_selfintersecting.obj", "pose": {"translation": [1, 0, 0]}},)"
      R"({"id": "g3", "mesh": ")" + e + R"(epfl_ex19_stone_054_genus2.obj", "pose": {"translation": [1, 0, 0]}}]})";
  const Scene s = read_scene_json(parse_json_exact(doc, "edge scene"), "");
  const Certify3dReport r = certify3d(s);
  CHECK_FALSE(r.feasible);
  CHECK_FALSE(r.stones[0].mesh_valid);
  REQUIRE(r.stones[0].mesh_error);
  CHECK(r.stones[0].mesh_error->code() == ErrorCode::mesh_open);
  CHECK_FALSE(r.stones[0].drop_distance);
  CHECK_FALSE(r.stones[1].mesh_valid);
  CHECK(r.stones[2].mesh_valid);  // genus 2 is a valid solid
  REQUIRE(r.pairs.size() >= 1);
  CHECK(r.pairs[0].a == 0);
  CHECK(r.pairs[0].b == 1);  // two copies of the open scan, shifted by 1: boxes meet
  CHECK(r.pairs[0].relation == PairRelation::unchecked);
  const OrderedJson j = to_json(r, s);
  CHECK(j["stones"][0]["valid"] == false);
  CHECK(j["stones"][0]["error"]["code"] == "mesh_open");
  CHECK(j["pairs"][0]["intersection_volume"].is_null());
}
