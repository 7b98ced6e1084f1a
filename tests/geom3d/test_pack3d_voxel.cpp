// pack3d voxel (issue #11 §2.2–2.4). Oracles: voxel occupancy from the exact vertices of box ∩ P
// (plane triples, Cramer's rule — no separating axes); the correlation by scattering every pair of
// occupied voxels (not the gather formula); hand-derived anchors, rounds and counts; certify3d (exact
// solids, independent of voxels) on every packed scene.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <map>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_voxel.hpp"
#include "packoracle/pack3d_voxel_json.hpp"
#include "tests/test_support.hpp"
#include "tests/geom3d/box_mesh.hpp"

using namespace packoracle;
using packoracle::test::Q;

namespace {

Rational R(long n, long d) { return ratio(n, d); }

Mesh tetra(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Mesh m;
  m.vertices = {a, b, c, d};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  if (sgn(mesh_volume(m)) < 0)
    for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}



// Halfspaces n·x ≤ d of a convex outward mesh (one per face).
struct Half {
  Point3 n;
  Rational d;
};
std::vector<Half> halfspaces(const Mesh& m) {
  std::vector<Half> h;
  for (const auto& f : m.faces) {
    const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
    const Point3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    h.push_back({n, n.x * a.x + n.y * a.y + n.z * a.z});
  }
  return h;
}
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
int side_convex(const std::vector<Half>& hs, const Point3& p) {
  int s = 1;
  for (const Half& h : hs) {
    const int c = cmp(dot(h.n, p), h.d);
    if (c > 0) return -1;
    if (c == 0) s = 0;
  }
  return s;
}

// Oracle: vertices of the polytope [lo, lo+v]³ ∩ P (every triple of the 6 + |faces| planes solved by
// Cramer's rule, kept if it satisfies every inequality). closed: meets iff a vertex exists; open:
// iff the mean of the vertices is strictly inside the box (a convex subset of a box missing its
// interior lies in one face, where the mean stays).
bool oracle_meets(const std::vector<Half>& hs, const Point3& lo, const Rational& v, bool open) {
  std::vector<Half> all = hs;
  const Point3 hi{lo.x + v, lo.y + v, lo.z + v};
  all.push_back({{1, 0, 0}, hi.x}), all.push_back({{-1, 0, 0}, -lo.x});
  all.push_back({{0, 1, 0}, hi.y}), all.push_back({{0, -1, 0}, -lo.y});
  all.push_back({{0, 0, 1}, hi.z}), all.push_back({{0, 0, -1}, -lo.z});
  std::vector<Point3> verts;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      for (std::size_t k = j + 1; k < all.size(); ++k) {
        const Point3 &a = all[i].n, &b = all[j].n, &c = all[k].n;
        const Rational det = a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
        if (sgn(det) == 0) continue;
        const Rational &d1 = all[i].d, &d2 = all[j].d, &d3 = all[k].d;
        const Rational x = (d1 * (b.y * c.z - b.z * c.y) - a.y * (d2 * c.z - b.z * d3) + a.z * (d2 * c.y - b.y * d3)) / det;
        const Rational y = (a.x * (d2 * c.z - b.z * d3) - d1 * (b.x * c.z - b.z * c.x) + a.z * (b.x * d3 - d2 * c.x)) / det;
        const Rational z = (a.x * (b.y * d3 - d2 * c.y) - a.y * (b.x * d3 - d2 * c.x) + d1 * (b.x * c.y - b.y * c.x)) / det;
        const Point3 p{x, y, z};
        bool ok = true;
        for (const Half& h : all) ok = ok && dot(h.n, p) <= h.d;
        if (ok) verts.push_back(p);
      }
  if (verts.empty()) return false;
  if (!open) return true;
  Point3 m{0, 0, 0};
  for (const Point3& p : verts) m.x += p.x, m.y += p.y, m.z += p.z;
  const Rational cnt(static_cast<long>(verts.size()));
  m = {m.x / cnt, m.y / cnt, m.z / cnt};
  return lo.x < m.x && m.x < hi.x && lo.y < m.y && m.y < hi.y && lo.z < m.z && m.z < hi.z;
}

void check_voxelization(const Mesh& m, const Point3& origin, const Rational& v, VoxelOccupancy model) {
  const auto hs = halfspaces(m);
  const VoxelGrid g = voxelize_solid(m, origin, v, model, [&](const Point3& p) { return side_convex(hs, p); });
  const Box3 bb = bounding_box(m);
  auto idx = [&](const Rational& x, const Rational& o) {
    const Rational q = (x - o) / v;
    mpz_class f;
    mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
    return f.get_si();
  };
  std::size_t expected = 0;
  for (long z = idx(bb.min.z, origin.z) - 2; z <= idx(bb.max.z, origin.z) + 1; ++z)
    for (long x = idx(bb.min.x, origin.x) - 2; x <= idx(bb.max.x, origin.x) + 1; ++x)
      for (long y = idx(bb.min.y, origin.y) - 2; y <= idx(bb.max.y, origin.y) + 1; ++y) {
        const Point3 lo{origin.x + v * x, origin.y + v * y, origin.z + v * z};
        const bool want = oracle_meets(hs, lo, v, model == VoxelOccupancy::open);
        expected += want;
        INFO("voxel " << x << "," << y << "," << z << " model " << to_string(model));
        CHECK(g.occupied(x, y, z) == want);
      }
  CHECK(g.count() == expected);
}

}  // namespace

TEST_CASE("voxel: occupancy of tetrahedra equals the exact box ∩ P vertex oracle", "[pack3d_voxel]") {
  // generic rational position
  const Mesh t1 = tetra({R(1, 3), R(1, 7), Q("0.2")}, {Q("2.9"), Q("0.3"), Q("0.1")}, {Q("0.5"), Q("2.6"), Q("0.4")},
                        {Q("0.7"), Q("0.9"), Q("2.45")});
  // faces and vertices on grid planes (touching everywhere)
  const Mesh t2 = tetra({0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2});
  for (auto model : {VoxelOccupancy::closed, VoxelOccupancy::open}) {
    check_voxelization(t1, {0, 0, 0}, R(1, 2), model);
    check_voxelization(t1, {R(1, 3), R(1, 7), Q("0.2")}, R(2, 3), model);
    check_voxelization(t2, {0, 0, 0}, R(1, 2), model);
    check_voxelization(t2, {R(-1, 4), 0, R(1, 4)}, R(1, 2), model);
  }
}

TEST_CASE("voxel: hand counts of a unit cube (closed model pads touching voxels, open does not)", "[pack3d_voxel]") {
  const Mesh c = test::box_mesh({0, 0, 0}, {1, 1, 1});
  const auto hs = halfspaces(c);
  auto in = [&](const Point3& p) { return side_convex(hs, p); };
  CHECK(voxelize_solid(c, {0, 0, 0}, 1, VoxelOccupancy::closed, in).count() == 27);  // {-1,0,1}³
  CHECK(voxelize_solid(c, {0, 0, 0}, 1, VoxelOccupancy::open, in).count() == 1);
  CHECK(voxelize_solid(c, {0, 0, 0}, R(1, 2), VoxelOccupancy::open, in).count() == 8);
  CHECK(voxelize_solid(c, {0, 0, 0}, R(1, 2), VoxelOccupancy::closed, in).count() == 64);  // {-1..2}³
  // a big cube at v = 1/4: the interior voxels come from the point-in-solid components
  const Mesh big = test::box_mesh({R(1, 8), R(1, 8), R(1, 8)}, {R(15, 8), R(15, 8), R(15, 8)});
  const auto hb = halfspaces(big);
  CHECK(voxelize_solid(big, {0, 0, 0}, R(1, 4), VoxelOccupancy::open, [&](const Point3& p) { return side_convex(hb, p); }).count() ==
        8 * 8 * 8);
}

TEST_CASE("voxel: box–triangle test on touching and binary64 coordinates", "[pack3d_voxel]") {
  const std::array<Point3, 3> t{Point3{1, 0, 0}, Point3{2, 0, 0}, Point3{1, 1, 0}};  // touches the box face x = 1
  CHECK(voxel_meets_triangle({0, 0, 0}, 1, t, false));
  CHECK_FALSE(voxel_meets_triangle({0, 0, 0}, 1, t, true));
  // a triangle through the box's corner region passing just outside its edge
  const Rational e = apply_number_model(Q("0.1"), NumberModel::binary64);  // 0.1000000000000000055…
  const std::array<Point3, 3> u{Point3{e + 1, 0, -5}, Point3{e + 1, 0, 5}, Point3{0, e + 1, 0}};
  // plane x + y = 1 + e at y = 0 .. line: the box [0,1]³ reaches x + y = 2 > 1 + e: meets
  CHECK(voxel_meets_triangle({0, 0, 0}, 1, u, true));
  const std::array<Point3, 3> w{Point3{e + 2, 0, -5}, Point3{e + 2, 0, 5}, Point3{0, e + 2, 0}};  // x + y = 2 + e: misses
  CHECK_FALSE(voxel_meets_triangle({0, 0, 0}, 1, w, false));
  const std::array<Point3, 3> x{Point3{2, 0, -5}, Point3{2, 0, 5}, Point3{0, 2, 0}};  // x + y = 2: touches the edge
  CHECK(voxel_meets_triangle({0, 0, 0}, 1, x, false));
  CHECK_FALSE(voxel_meets_triangle({0, 0, 0}, 1, x, true));
}

TEST_CASE("voxel: the correlation's zero set equals a brute-force overlap count", "[pack3d_voxel]") {
  VoxelGrid o;
  o.n = {7, 6, 9};
  o.cells.assign(7 * 6 * 9, 0);
  for (std::size_t i = 0; i < o.cells.size(); ++i) o.cells[i] = i < 7 * 6 * 6 && i * 7919 % 13 < 2;  // fixed pattern, z < 6
  const Mesh t = tetra({R(1, 3), R(1, 7), Q("0.2")}, {Q("2.9"), Q("0.3"), Q("0.1")}, {Q("0.5"), Q("2.6"), Q("0.4")},
                       {Q("0.7"), Q("0.9"), Q("2.45")});
  const auto hs = halfspaces(t);
  const VoxelGrid m = voxelize_solid(t, {0, 0, 0}, 1, VoxelOccupancy::open, [&](const Point3& p) { return side_convex(hs, p); });
  REQUIRE(m.count() > 3);
  const Correlation c = cross_correlation(o, m);
  // scatter: every (occupied container voxel u, occupied mask voxel k) adds 1 at anchor u − k
  std::map<std::array<long, 3>, long> hits;
  for (long z = 0; z < o.n[2]; ++z)
    for (long x = 0; x < o.n[0]; ++x)
      for (long y = 0; y < o.n[1]; ++y)
        if (o.occupied(x, y, z))
          for (long kz = m.lo[2]; kz < m.lo[2] + m.n[2]; ++kz)
            for (long kx = m.lo[0]; kx < m.lo[0] + m.n[0]; ++kx)
              for (long ky = m.lo[1]; ky < m.lo[1] + m.n[1]; ++ky)
                if (m.occupied(kx, ky, kz)) ++hits[{x - kx, y - ky, z - kz}];
  long zeros = 0;
  for (long az = c.a_lo[2]; az < c.a_lo[2] + c.count[2]; ++az)
    for (long ax = c.a_lo[0]; ax < c.a_lo[0] + c.count[0]; ++ax)
      for (long ay = c.a_lo[1]; ay < c.a_lo[1] + c.count[1]; ++ay) {
        const auto it = hits.find({ax, ay, az});
        CHECK(c.at(ax, ay, az) == (it == hits.end() ? 0 : it->second));
        zeros += c.at(ax, ay, az) == 0;
      }
  CHECK(zeros > 0);
  // the deepest-bottom-left anchor (§2.4 from the top of the grid) is the first zero in (a_z, a_x, a_y)
  std::optional<std::array<long, 3>> first;
  for (long az = c.a_lo[2]; az < c.a_lo[2] + c.count[2] && !first; ++az)
    for (long ax = c.a_lo[0]; ax < c.a_lo[0] + c.count[0] && !first; ++ax)
      for (long ay = c.a_lo[1]; ay < c.a_lo[1] + c.count[1] && !first; ++ay)
        if (!hits.count({ax, ay, az})) first = std::array<long, 3>{ax, ay, az};
  REQUIRE(first);
  // start the stone at the last zero: relaxation must take it to the first one
  std::vector<VoxelSlot> slots(1);
  std::optional<std::array<long, 3>> last;
  for (long az = c.a_lo[2]; az < c.a_lo[2] + c.count[2]; ++az)
    for (long ax = c.a_lo[0]; ax < c.a_lo[0] + c.count[0]; ++ax)
      for (long ay = c.a_lo[1]; ay < c.a_lo[1] + c.count[1]; ++ay)
        if (!hits.count({ax, ay, az})) last = std::array<long, 3>{ax, ay, az};
  slots[0].anchor = *last;
  REQUIRE((*last)[2] > (*first)[2]);
  const VoxelRelaxation r = relax_voxels(o, {{m}}, {{Rational(1)}}, slots, {0}, 10);
  CHECK(r.fixpoint);
  CHECK(*slots[0].anchor == *first);
  CHECK(zeros < c.count[0] * c.count[1] * c.count[2]);  // the pattern blocks some anchors
}

TEST_CASE("voxel §2.4: relaxation moves a stone down a second time (hand-built)", "[pack3d_voxel]") {
  // container 2 × 1 × 5 voxels; A = bar (2 voxels along x), E, F = single voxels
  VoxelGrid cont;
  cont.n = {2, 1, 5};
  cont.cells.assign(10, 0);
  VoxelGrid bar, cube;
  bar.n = {2, 1, 1}, bar.cells = {1, 1};
  cube.n = {1, 1, 1}, cube.cells = {1};
  std::vector<VoxelSlot> slots(3);
  slots[0].anchor = std::array<long, 3>{0, 0, 3};  // A
  slots[1].anchor = std::array<long, 3>{0, 0, 1};  // E, above the hole at (0, 0)
  slots[2].anchor = std::array<long, 3>{1, 0, 0};  // F, on the floor
  std::vector<char> cert;
  const VoxelRelaxation r = relax_voxels(cont, {{bar}, {cube}, {cube}}, {{1}, {1}, {1}}, slots, {0, 1, 2}, 10, &cert);
  // round 1: A 3 → 2 (row 1 holds E), E 1 → 0; round 2: A 2 → 1; round 3 moves nothing
  CHECK(r.fixpoint);
  CHECK(r.rounds == 3);
  CHECK(r.moved_per_round == std::vector<std::size_t>{2, 1, 0});
  CHECK(r.max_dz_per_round == std::vector<long>{1, 1, 0});
  CHECK(*slots[0].anchor == std::array<long, 3>{0, 0, 1});
  CHECK(slots[0].moves == 2);
  CHECK(*slots[1].anchor == std::array<long, 3>{0, 0, 0});
  CHECK(*slots[2].anchor == std::array<long, 3>{1, 0, 0});
  CHECK(cert == std::vector<char>{1, 1, 1});
  // with max_rounds = 2 the fixpoint is not reached
  slots[0].anchor = std::array<long, 3>{0, 0, 3}, slots[1].anchor = std::array<long, 3>{0, 0, 1};
  CHECK_FALSE(relax_voxels(cont, {{bar}, {cube}, {cube}}, {{1}, {1}, {1}}, slots, {0, 1, 2}, 2).fixpoint);
}

TEST_CASE("voxel: a void under an overhang is filled (a heightmap would stack on top)", "[pack3d_voxel]") {
  // container 3 × 1 × 10; pillar P (1×1×2), slab S (3×1×1), cube C; input order
  const Scene s = test::stones_scene({{0, 0, 0}, {3, 1, 10}}, {test::box_mesh({0, 0, 0}, {1, 1, 2}), test::box_mesh({5, 5, 5}, {8, 6, 6}),
                                                    test::box_mesh({R(1, 3), 0, 0}, {R(4, 3), 1, 1})});
  VoxelPackOptions o;
  o.voxel = 1;
  o.turns = AxisTurns::identity;
  o.occupancy = VoxelOccupancy::open;
  o.order = VoxelOrder::input;
  const VoxelPackResult r = pack3d_voxel(s, o);
  REQUIRE(r.placed_count() == 3);
  CHECK(r.stones[0].anchor == std::array<long, 3>{0, 0, 0});
  CHECK(r.stones[1].anchor == std::array<long, 3>{0, 0, 2});  // on the pillar
  CHECK(r.stones[2].anchor == std::array<long, 3>{1, 0, 0});  // under the slab
  CHECK(r.stones[2].pose.translation == Point3{R(2, 3), 0, 0});
  CHECK(r.certify.feasible);
  CHECK(r.certify.metrics.used_height == 3);
  CHECK(*r.certify.metrics.rho_honest == R(6, 9));  // (2 + 3 + 1) / (3 · 3)
  // the closed model pads the unit boxes by a voxel: the cube no longer fits under the slab at v = 1
  o.occupancy = VoxelOccupancy::closed;
  const VoxelPackResult rc = pack3d_voxel(s, o);
  CHECK(rc.certify.feasible);
}

TEST_CASE("voxel: typed errors", "[pack3d_voxel]") {
  Scene s = test::stones_scene({{0, 0, 0}, {3, 3, 3}}, {test::box_mesh({0, 0, 0}, {1, 1, 1})});
  VoxelPackOptions o;
  o.voxel = 0;
  CHECK_THROWS_AS(pack3d_voxel(s, o), Error);
  o.voxel = 1;
  s.stones[0].pose.translation.x = 1;
  try {
    pack3d_voxel(s, o);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::invalid_argument);
    CHECK(e.item() == 0L);
  }
}

// ---- properties -------------------------------------------------------------------------------
TEST_CASE("voxel properties: every packed scene certifies; reruns are byte-identical", "[property][pack3d_voxel]") {
  rc::prop("random boxes / tetrahedra with rational (and binary64) coordinates pack feasibly", [] {
    const int count = *rc::gen::inRange(1, 4);
    const bool binary = *rc::gen::arbitrary<bool>();
    auto num = [&](int lo, int hi) {
      const int den = *rc::gen::inRange(1, 9);
      Rational q = R(*rc::gen::inRange(lo * den, hi * den), den);
      return binary ? apply_number_model(q / 10, NumberModel::binary64) * 10 : q;
    };
    std::vector<Mesh> ms;
    for (int i = 0; i < count; ++i) {
      const Point3 lo{num(-3, 3), num(-3, 3), num(-3, 3)};
      if (*rc::gen::arbitrary<bool>()) {
        const Point3 hi{lo.x + num(1, 3), lo.y + num(1, 3), lo.z + num(1, 3)};
        ms.push_back(test::box_mesh(lo, hi));
      } else {
        Mesh t = tetra(lo, {lo.x + num(1, 3), lo.y, lo.z}, {lo.x, lo.y + num(1, 3), lo.z}, {lo.x + num(0, 1), lo.y + num(0, 1), lo.z + num(1, 3)});
        ms.push_back(t);
      }
    }
    const Scene s = test::stones_scene({{0, 0, 0}, {num(3, 6), num(3, 6), 20}}, ms);
    VoxelPackOptions o;
    o.voxel = R(*rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4));
    o.turns = *rc::gen::arbitrary<bool>() ? AxisTurns::z : AxisTurns::identity;
    o.occupancy = *rc::gen::arbitrary<bool>() ? VoxelOccupancy::open : VoxelOccupancy::closed;
    o.settle = *rc::gen::arbitrary<bool>();
    const VoxelPackResult r = pack3d_voxel(s, o);  // throws internal if certify3d rejects it
    RC_ASSERT(r.certify.feasible);
    RC_ASSERT(certify3d(r.scene).counts.overlapping_pairs == 0u);
    RC_ASSERT(r.relaxation.fixpoint);
    for (const VoxelStone& st : r.stones) RC_ASSERT(!st.placed || st.no_deeper_anchor);
    RC_ASSERT(dump(to_json(pack3d_voxel(s, o))) == dump(to_json(r)));
  });
}

TEST_CASE("voxel: free voxels of a mesh container are exactly the voxels inside it (corner oracle)", "[pack3d_voxel]") {
  // convex container: a closed box lies in it iff its 8 corners do (independent of the surface test)
  const Mesh t = tetra({Q("-0.5"), Q("-0.25"), 0}, {Q("6.5"), 0, Q("0.5")}, {0, Q("5.75"), Q("0.25")}, {Q("1.5"), Q("1.5"), Q("5.5")});
  Scene s = test::stones_scene({}, {});
  s.container_kind = Scene::ContainerKind::mesh;
  s.container_mesh = t;
  s.box = bounding_box(t);
  const auto hs = halfspaces(t);
  for (const Rational v : {Rational(1), R(1, 2), R(3, 4)}) {
    const VoxelGrid g = container_voxels(s, v);
    std::size_t free = 0;
    for (long z = 0; z < g.n[2]; ++z)
      for (long x = 0; x < g.n[0]; ++x)
        for (long y = 0; y < g.n[1]; ++y) {
          bool inside = true;
          for (int c = 0; c < 8; ++c) {
            const Point3 p{s.box.min.x + v * (x + (c & 1)), s.box.min.y + v * (y + (c >> 1 & 1)), s.box.min.z + v * (z + (c >> 2 & 1))};
            inside = inside && side_convex(hs, p) >= 0;
          }
          free += inside;
          INFO("v " << to_string(v) << " voxel " << x << "," << y << "," << z);
          CHECK(g.occupied(x, y, z) == !inside);
        }
    CHECK(free > 0);
    CHECK(g.count() + free == g.cells.size());
  }
}
