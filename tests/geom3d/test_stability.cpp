// stability: exact equilibrium verdicts with certificates (issue #10; docs/stability.md).
// Oracles: hand-derived verdicts (tan α vs μ, COM over the support edge, ...) and an independent
// verifier written here: an ADMISSIBLE force set must balance every free stone exactly and lie in the
// TRUE Coulomb cone (f·n ≥ 0, |f_t|² ≤ μ² f_n², no pyramid involved); a NOT_ADMISSIBLE Farkas vector
// must be non-positive on the true cone of every contact (its dual-cone test) and positive on gravity.
#include <gmp.h>
#include <sys/wait.h>

#include <cerrno>

#include <catch2/catch.hpp>
#include <thread>

#include "packoracle/certify3d.hpp"
#include "packoracle/stability3d.hpp"
#include "packoracle/resource_limits.hpp"
#include "src/pack3d/lp_qsopt.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& a, const Point3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

StabilityReport judge(const std::string& name, const char* mu, std::vector<std::string> fixed = {}) {
  StabilityOptions o;
  o.friction = Q(mu);
  o.fixed = std::move(fixed);
  return stability(read_scene(fixture("settle/" + name)), o);
}

// Independent check of an admissible force set (true cone, exact balance about the origin).
bool forces_balance(const StabilityReport& r, const Rational& mu) {
  const std::size_t n = r.stones.size();
  std::vector<Point3> F(n, Point3{0, 0, 0}), T(n, Point3{0, 0, 0});
  for (std::size_t c = 0; c < r.contacts.size(); ++c) {
    const Contact& ct = r.contacts[c];
    for (std::size_t p = 0; p < ct.points.size(); ++p) {
      const Point3& f = r.forces[c][p];
      const Rational fn = dot(f, ct.normal), nn = dot(ct.normal, ct.normal);
      if (sgn(fn) < 0) return false;
      if (dot(f, f) * nn - fn * fn > mu * mu * fn * fn) return false;  // |f_t|² nn ≤ μ² fn²... scaled by nn
      const Point3 t = cross(ct.points[p], f);
      F[ct.a] = {F[ct.a].x + f.x, F[ct.a].y + f.y, F[ct.a].z + f.z};
      T[ct.a] = {T[ct.a].x + t.x, T[ct.a].y + t.y, T[ct.a].z + t.z};
      if (ct.other == ContactOther::stone) {
        F[ct.b] = {F[ct.b].x - f.x, F[ct.b].y - f.y, F[ct.b].z - f.z};
        T[ct.b] = {T[ct.b].x - t.x, T[ct.b].y - t.y, T[ct.b].z - t.z};
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (r.stones[i].fixed) continue;
    const Point3 w{0, 0, -r.stones[i].mass};
    const Point3 tw = cross(r.stones[i].com, w);
    if (F[i].x + w.x != 0 || F[i].y + w.y != 0 || F[i].z + w.z != 0) return false;
    if (T[i].x + tw.x != 0 || T[i].y + tw.y != 0 || T[i].z + tw.z != 0) return false;
  }
  return true;
}

// Independent check of a Farkas vector y (rows 6k..6k+5: force, torque about the COM of
// free_stones[k]): for every contact point, g = Σ± (v + w × (p − c)) must satisfy −g ∈ C*(μ, n),
// i.e. h = −g has h·n ≥ 0 and (h·n)² ≥ μ² (|n|² h·h − (h·n)²); and Σ m_k v_k.z > 0.
bool farkas_proves(const StabilityReport& r, const Rational& mu) {
  const auto& y = r.circumscribed.farkas;
  std::vector<long> k_of(r.stones.size(), -1);
  for (std::size_t k = 0; k < r.free_stones.size(); ++k) k_of[r.free_stones[k]] = static_cast<long>(k);
  auto vel = [&](std::size_t stone, const Point3& p) -> Point3 {
    const long k = k_of[stone];
    if (k < 0) return {0, 0, 0};
    const Point3 v{y[6 * k], y[6 * k + 1], y[6 * k + 2]}, w{y[6 * k + 3], y[6 * k + 4], y[6 * k + 5]};
    const Point3 wr = cross(w, sub(p, r.stones[stone].com));
    return {v.x + wr.x, v.y + wr.y, v.z + wr.z};
  };
  for (const Contact& ct : r.contacts)
    for (const Point3& p : ct.points) {
      Point3 g = vel(ct.a, p);
      if (ct.other == ContactOther::stone) {
        const Point3 gb = vel(ct.b, p);
        g = {g.x - gb.x, g.y - gb.y, g.z - gb.z};
      }
      const Point3 h{-g.x, -g.y, -g.z};
      const Rational hn = dot(h, ct.normal), nn = dot(ct.normal, ct.normal);
      if (sgn(hn) < 0) return false;
      if (hn * hn < mu * mu * (nn * dot(h, h) - hn * hn)) return false;
    }
  Rational by = 0;
  for (std::size_t k = 0; k < r.free_stones.size(); ++k) by += r.stones[r.free_stones[k]].mass * y[6 * k + 2];
  return sgn(by) > 0;
}

}  // namespace

TEST_CASE("stability: a block on a ramp stands iff tan(alpha) = 3/4 <= mu", "[stability]") {
  const StabilityReport at = judge("ramp.json", "3/4", {"ramp"});
  CHECK(at.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(at, Q("3/4")));
  const StabilityReport above = judge("ramp.json", "0.9", {"ramp"});
  CHECK(above.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(above, Q("0.9")));
  const StabilityReport below = judge("ramp.json", "0.7499", {"ramp"});
  CHECK(below.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(below, Q("0.7499")));
  // the contact is the block's whole bottom face, normal (3, 0, 4) up to scale
  bool slope = false;
  for (const Contact& c : at.contacts)
    if (c.other == ContactOther::stone) {
      slope = true;
      CHECK(c.points.size() == 4);
      CHECK(c.normal.x * 4 == c.normal.z * 3 * (c.a == 1 ? 1 : 1));
      CHECK(c.normal.y == 0);
    }
  CHECK(slope);
}

// Regression (issue #10): these LPs need QSopt_ex's precision escalation, which aborted in-process
// (free(): invalid pointer in mpf_QSset_precision) once GMP's allocator was restored; now forked.
TEST_CASE("stability: overhang, COM on / just past the support edge", "[stability]") {
  const StabilityReport edge = judge("overhang_1_2.json", "0", {"base"});
  CHECK(edge.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(edge, 0));
  CHECK(edge.stones[1].com_over_support);
  const StabilityReport in = judge("overhang_49_100.json", "0.5", {"base"});
  CHECK(in.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(in, Q("0.5")));
  const StabilityReport out = judge("overhang_500000001_1000000000.json", "0.5", {"base"});
  CHECK(out.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(out, Q("0.5")));
  CHECK_FALSE(out.stones[1].com_over_support);
  REQUIRE(out.stones[1].witness_edge);
  CHECK(out.stones[1].witness_edge->first.x == 1);  // the support edge x = 1
  CHECK(out.stones[1].witness_edge->second.x == 1);
}

TEST_CASE("stability: two-block stack and three-block arch stand", "[stability]") {
  const StabilityReport s = judge("stack2.json", "0.3");
  CHECK(s.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(s, Q("0.3")));
  CHECK(s.free_stones.size() == 2);
  const StabilityReport a = judge("arch.json", "0.3");
  CHECK(a.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(a, Q("0.3")));
  // without the right pillar the lintel (COM x = 3/2) overhangs the left pillar (x ≤ 1)
  Scene sc = read_scene(fixture("settle/arch.json"));
  sc.stones.erase(sc.stones.begin() + 1);
  StabilityOptions o;
  o.friction = Q("0.3");
  const StabilityReport b = stability(sc, o);
  CHECK(b.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(b, Q("0.3")));
}

TEST_CASE("stability: a stone on a point contact", "[stability]") {
  const StabilityReport p = judge("point.json", "0");
  REQUIRE(p.contacts.size() == 1);
  CHECK(p.contacts[0].kind == ContactKind::point);
  CHECK(p.verdict == StabilityVerdict::admissible);  // COM exactly above the apex
  CHECK(forces_balance(p, 0));
  const StabilityReport q = judge("point_off.json", "1");
  CHECK(q.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(q, 1));
}

// Regression (issue #10): QSopt_ex's allocator must never become the caller's, and solves from two
// threads at once must not interfere (each runs in its own child process). Oracle: the hand-derived
// verdicts above and the independent verifiers; GMP's memory functions compared by address.
TEST_CASE("stability: two threads at once, caller's GMP allocator untouched", "[stability]") {
  void* (*a0)(size_t);
  void* (*r0)(void*, size_t, size_t);
  void (*f0)(void*, size_t);
  mp_get_memory_functions(&a0, &r0, &f0);
  const Scene arch = read_scene(fixture("settle/arch.json"));
  const Certify3dReport c_before = certify3d(arch, {2});  // certify3d --jobs 2 in the same process
  StabilityReport r1, r2;
  std::thread t1([&] { r1 = judge("overhang_500000001_1000000000.json", "0.5", {"base"}); });
  std::thread t2([&] { r2 = judge("arch.json", "0.3"); });
  t1.join(), t2.join();
  CHECK(r1.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(r1, Q("0.5")));
  CHECK(r2.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(r2, Q("0.3")));
  void* (*a1)(size_t);
  void* (*r1f)(void*, size_t, size_t);
  void (*f1)(void*, size_t);
  mp_get_memory_functions(&a1, &r1f, &f1);
  CHECK(a1 == a0);
  CHECK(r1f == r0);
  CHECK(f1 == f0);
  const Certify3dReport c_after = certify3d(arch, {2});  // threads allocating GMP numbers after the solves
  CHECK(c_before.feasible == c_after.feasible);
  CHECK(c_after.counts.touching_pairs == c_before.counts.touching_pairs);
  CHECK(c_after.counts.overlapping_pairs == 0);  // the arch's blocks touch, never overlap
  // numbers made before and after the solves are freed by the same allocator (no crash)
  const Rational big = Rational(mpz_class("123456789012345678901234567890")) / 7 * 3 / 11;
  CHECK(big == Rational(mpz_class("52910052433862433814814814810")) / 11);
}

TEST_CASE("stability: a block wedged between two walls holds by friction only", "[stability]") {
  const StabilityReport w = judge("wedged.json", "0.5");
  CHECK(w.contacts.size() == 2);
  CHECK(w.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(w, Q("0.5")));
  const StabilityReport z = judge("wedged.json", "0");
  CHECK(z.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(z, 0));
}

TEST_CASE("stability: between the pyramids the verdict is undecided, with the friction bracket", "[stability]") {
  // The ramp of ramp.json turned about z by (3/5, 4/5): the up-slope direction is no pyramid axis,
  // so at mu = tan(alpha) = 3/4 the inscribed pyramid falls short and the circumscribed one suffices.
  const StabilityReport u = judge("ramp_rot.json", "3/4", {"ramp"});
  CHECK(u.verdict == StabilityVerdict::undecided);
  CHECK(u.inscribed.solved);
  CHECK_FALSE(u.inscribed.feasible);
  CHECK(u.circumscribed.feasible);
  CHECK(u.mu_in_sq < Q("9/16"));
  CHECK(u.mu_out_sq > Q("9/16"));
  const StabilityReport hi = judge("ramp_rot.json", "0.9", {"ramp"});
  CHECK(hi.verdict == StabilityVerdict::admissible);
  CHECK(forces_balance(hi, Q("0.9")));
  const StabilityReport lo = judge("ramp_rot.json", "0.65", {"ramp"});
  CHECK(lo.verdict == StabilityVerdict::not_admissible);
  CHECK(farkas_proves(lo, Q("0.65")));
}

// The solver process (issue #10): the private LP wrapper directly. Oracle: a 2×3 system solved by
// hand; past the input budget's deadline: a typed limit and no child left behind (no zombie).
TEST_CASE("stability: LP child process answers, and is killed past the input deadline", "[stability]") {
  using detail3d::SparseEntry;
  // x0 + x1 = 1, x1 - x2 = 2, x ≥ 0: x1 ≤ 1 and x1 ≥ 2, infeasible (e.g. y = (-1, 1): Aᵀy =
  // (-1, 0, -1) ≤ 0, bᵀy = 1 > 0). With b = (1, 1/2): x = (1/2, 1/2, 0) is feasible.
  const std::vector<SparseEntry> a = {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 2, -1}};
  const detail3d::FeasibilityResult r = detail3d::lp_feasibility(2, 3, a, {1, 2});
  REQUIRE(r.status == detail3d::FeasibilityResult::Status::infeasible);
  REQUIRE(r.y.size() == 2);
  const Rational c0 = r.y[0], c1 = r.y[0] + r.y[1], c2 = -r.y[1];  // Aᵀy by hand
  CHECK(sgn(c0) <= 0);
  CHECK(sgn(c1) <= 0);
  CHECK(sgn(c2) <= 0);
  CHECK(sgn(Rational(r.y[0] + 2 * r.y[1])) > 0);
  const detail3d::FeasibilityResult f = detail3d::lp_feasibility(2, 3, a, {1, Rational(1, 2)});
  REQUIRE(f.status == detail3d::FeasibilityResult::Status::feasible);
  CHECK(f.x[0] + f.x[1] == 1);
  CHECK(f.x[1] - f.x[2] == Rational(1, 2));
  const std::vector<Rational> b{1, 2};
  bool limit = false;
  {
    limits::BudgetScope scope(limits::Budget{1e-9, 0});  // no Catch macro inside: allocations refused
    try {
      detail3d::lp_feasibility(2, 3, a, b);
    } catch (const limits::LimitExceeded&) {  // from checkpoint() while the child runs
      limit = true;
    } catch (const std::bad_alloc&) {  // AllocationRefused: the deadline passed before the fork
      limit = true;
    }
  }
  CHECK(limit);
  errno = 0;
  CHECK(::waitpid(-1, nullptr, WNOHANG) == -1);  // the killed child was reaped
  CHECK(errno == ECHILD);
}
