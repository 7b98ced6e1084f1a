// stability: per-stone verdicts (issue #10 "verdict per pile and per stone"; docs/stability.md
// §per-stone). Oracles: hand-derived verdicts (a cube whose COM lies past its support edge cannot
// stand, one resting with its whole face on the floor can, a stone touching nothing falls) and an
// independent verifier written here: a local force set must balance its stone alone exactly with
// every force in the TRUE Coulomb cone; a local Farkas (v, ω) must be non-positive on the true cone
// at every contact point of the stone and positive on gravity.
#include <catch2/catch.hpp>

#include "packoracle/stability3d.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 neg(const Point3& a) { return {-a.x, -a.y, -a.z}; }
Point3 cross(const Point3& a, const Point3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

bool in_cone(const Point3& f, const Point3& n, const Rational& mu) {
  const Rational fn = dot(f, n), nn = dot(n, n);
  return sgn(fn) >= 0 && dot(f, f) * nn - fn * fn <= mu * mu * fn * fn;
}

std::size_t index_of(const StabilityReport& r, std::size_t stone) {
  for (std::size_t k = 0; k < r.free_stones.size(); ++k)
    if (r.free_stones[k] == stone) return k;
  FAIL("not a free stone");
  return 0;
}

// Local forces balance stone i alone (about the origin), each in its contact's true cone.
bool local_forces_ok(const StabilityReport& r, std::size_t i, const Rational& mu) {
  const StoneVerdict& v = r.stone_verdicts[index_of(r, i)];
  Point3 F{0, 0, -r.stones[i].mass}, T = cross(r.stones[i].com, Point3{0, 0, -r.stones[i].mass});
  for (const LocalForce& lf : v.forces) {
    const Contact& c = r.contacts.at(lf.contact);
    const bool mine = c.a == i, theirs = c.other == ContactOther::stone && c.b == i;
    if (!mine && !theirs) return false;
    if (!in_cone(mine ? lf.force : neg(lf.force), c.normal, mu)) return false;
    F = add(F, lf.force);
    T = add(T, cross(c.points.at(lf.point), lf.force));
  }
  return F == Point3{0, 0, 0} && T == Point3{0, 0, 0};
}

// Local Farkas (v, ω) of stone i: at each contact point p, the velocity u = v + ω × (p − c) of stone i
// (the other body still) must make h = −(±u) a member of the dual cone; m v_z > 0.
bool local_farkas_ok(const StabilityReport& r, std::size_t i, const Rational& mu) {
  const std::vector<Rational>& y = r.stone_verdicts[index_of(r, i)].farkas;
  if (y.size() != 6) return false;
  const Point3 v{y[0], y[1], y[2]}, w{y[3], y[4], y[5]};
  for (const Contact& c : r.contacts) {
    const bool mine = c.a == i, theirs = c.other == ContactOther::stone && c.b == i;
    if (!mine && !theirs) continue;
    for (const Point3& p : c.points) {
      Point3 g = add(v, cross(w, sub(p, r.stones[i].com)));
      if (theirs) g = neg(g);
      const Point3 h = neg(g);
      const Rational hn = dot(h, c.normal), nn = dot(c.normal, c.normal);
      if (sgn(hn) < 0 || hn * hn < mu * mu * (nn * dot(h, h) - hn * hn)) return false;
    }
  }
  return sgn(Rational(r.stones[i].mass * v.z)) > 0;
}

StabilityReport judge(const Scene& s, const char* mu) {
  StabilityOptions o;
  o.friction = Q(mu);
  return stability(s, o);
}

}  // namespace

TEST_CASE("stability per stone: a cube on the floor stands, the cube overhanging it does not", "[stability]") {
  // base = [0,1]³ on the floor (free), top = base + (1/2 + 10⁻⁹, 0, 1): COM x = 1 + 10⁻⁹ > 1, the edge.
  const Scene sc = read_scene(fixture("settle/overhang_500000001_1000000000.json"));
  const StabilityReport r = judge(sc, "1/2");
  REQUIRE(r.verdict == StabilityVerdict::not_admissible);
  REQUIRE(r.free_stones.size() == 2);
  REQUIRE(r.stone_verdicts.size() == 2);
  CHECK(r.stone_verdicts[0].verdict == StabilityVerdict::admissible);  // base, top held fixed
  CHECK_FALSE(r.stone_verdicts[0].from_pile);
  CHECK(local_forces_ok(r, 0, Q("1/2")));
  CHECK(r.stone_verdicts[1].verdict == StabilityVerdict::not_admissible);  // top, base held fixed
  CHECK(local_farkas_ok(r, 1, Q("1/2")));
  // the pile's Farkas vector moves the top stone
  CHECK(std::find(r.farkas_stones.begin(), r.farkas_stones.end(), std::size_t(1)) != r.farkas_stones.end());
  // mutation check of the verifiers: the local certificates do not pass for the other stone's role
  CHECK_FALSE(local_farkas_ok(r, 0, Q("1/2")));
  // the top at x offset 49/100 stands, so does the pile, both stones from the pile's forces
  const StabilityReport s = judge(read_scene(fixture("settle/overhang_49_100.json")), "1/2");
  REQUIRE(s.verdict == StabilityVerdict::admissible);
  REQUIRE(s.stone_verdicts.size() == 2);
  for (const StoneVerdict& v : s.stone_verdicts) {
    CHECK(v.verdict == StabilityVerdict::admissible);
    CHECK(v.from_pile);
  }
  CHECK(s.farkas_stones.empty());
}

TEST_CASE("stability per stone: the arch without its right pillar, a stone touching nothing", "[stability]") {
  Scene sc = read_scene(fixture("settle/arch.json"));
  sc.stones.erase(sc.stones.begin() + 1);  // left pillar + lintel (COM x = 3/2 past the pillar's x ≤ 1)
  const StabilityReport b = judge(sc, "0.3");
  REQUIRE(b.verdict == StabilityVerdict::not_admissible);
  REQUIRE(b.stone_verdicts.size() == 2);
  CHECK(b.stone_verdicts[0].verdict == StabilityVerdict::admissible);  // the pillar on the floor
  CHECK(local_forces_ok(b, 0, Q("0.3")));
  CHECK(b.stone_verdicts[1].verdict == StabilityVerdict::not_admissible);  // the lintel
  CHECK(local_farkas_ok(b, 1, Q("0.3")));
  // lift the top cube of the overhang scene to z = 3: it touches nothing; certificate y = b = (0,0,m,0,0,0)
  Scene fl = read_scene(fixture("settle/overhang_49_100.json"));
  fl.stones[1].pose.translation.z = 3;
  fl.stones[1].placed = posed(fl.meshes[fl.stones[1].mesh_index], fl.stones[1].pose);
  const StabilityReport f = judge(fl, "1");
  REQUIRE(f.verdict == StabilityVerdict::not_admissible);
  REQUIRE(f.stone_verdicts.size() == 2);
  CHECK(f.stone_verdicts[0].verdict == StabilityVerdict::admissible);
  CHECK(f.stone_verdicts[1].verdict == StabilityVerdict::not_admissible);
  CHECK(f.stone_verdicts[1].columns == 0);
  CHECK(f.stone_verdicts[1].farkas == std::vector<Rational>{0, 0, 1, 0, 0, 0});  // mass 1 (unit cube)
  CHECK(local_farkas_ok(f, 1, 1));
  CHECK(f.farkas_stones == std::vector<std::size_t>{1});  // the base's rows are 0: it can stand
}

TEST_CASE("stability per stone: between the pyramids a stone is undecided", "[stability]") {
  StabilityOptions o;
  o.friction = Q("3/4");
  o.fixed = {"ramp"};
  const StabilityReport u = stability(read_scene(fixture("settle/ramp_rot.json")), o);
  REQUIRE(u.verdict == StabilityVerdict::undecided);
  REQUIRE(u.stone_verdicts.size() == 1);
  CHECK(u.stone_verdicts[0].verdict == StabilityVerdict::undecided);
  CHECK(u.stone_verdicts[0].reason.find("circumscribed") != std::string::npos);
}
