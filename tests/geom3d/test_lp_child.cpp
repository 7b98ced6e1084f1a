// The QSopt_ex child process's failure paths (issue #10; docs/stability.md §solver process): a child
// that aborts, segfaults, exits non-zero, sends garbage / a truncated answer / nothing, or hangs must
// give a typed undecided LP (Status::limit with a note), never a hang or a crash of the parent, and
// leave no zombie. Faults are injected by PACKORACLE_TEST_LP_FAULT (read by the child only).
// Oracle: the expected notes are the documented ones; the fault-free solve is the hand-solved
// 2×3 system of test_stability.cpp (x = (1/2, 1/2, 0)).
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>

#include <catch2/catch.hpp>

#include "packoracle/stability3d.hpp"
#include "src/pack3d/lp_qsopt.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using detail3d::FeasibilityResult;

namespace {

struct Fault {
  explicit Fault(const char* k) { ::setenv("PACKORACLE_TEST_LP_FAULT", k, 1); }
  ~Fault() { ::unsetenv("PACKORACLE_TEST_LP_FAULT"); }
};

FeasibilityResult solve_small(double limit = 0) {
  const std::vector<detail3d::SparseEntry> a = {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 2, -1}};
  return detail3d::lp_feasibility(2, 3, a, {1, Rational(1, 2)}, limit);
}

bool no_child_left() {
  errno = 0;
  return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

}  // namespace

TEST_CASE("LP child: crashes and bad answers give a typed undecided LP, no zombie", "[stability][lp_child]") {
  const std::vector<std::pair<const char*, const char*>> cases = {
      {"abort", "signal 6"}, {"segv", "signal 11"}, {"exit", "exited with status 9"},
      {"garbage", "bad number"}, {"truncated", "truncated"}, {"silent", "unexpected answer"}};
  for (const auto& [kind, note] : cases) {
    FeasibilityResult r;
    {
      Fault f(kind);
      r = solve_small();
    }
    INFO(kind << ": " << r.note);
    CHECK(r.status == FeasibilityResult::Status::limit);
    CHECK(r.note.find(note) != std::string::npos);
    CHECK(r.x.empty());
    CHECK(r.y.empty());
    CHECK(no_child_left());
  }
  // without the fault the same call solves (the injection is the only difference)
  const FeasibilityResult ok = solve_small();
  REQUIRE(ok.status == FeasibilityResult::Status::feasible);
  CHECK(ok.x[0] + ok.x[1] == 1);
  CHECK(ok.x[1] - ok.x[2] == Rational(1, 2));
}

TEST_CASE("LP child: a hanging child is killed past the LP time limit", "[stability][lp_child]") {
  const auto t0 = std::chrono::steady_clock::now();
  FeasibilityResult r;
  {
    Fault f("hang");
    r = solve_small(0.2);  // killed after 0.2 s + 1 s grace
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == FeasibilityResult::Status::limit);
  CHECK(r.note.find("killed") != std::string::npos);
  CHECK(s >= 1.2);
  CHECK(s < 30);
  CHECK(no_child_left());
}

TEST_CASE("LP child: stability with a crashing solver is undecided, pile and stones", "[stability][lp_child]") {
  StabilityOptions o;
  o.friction = Rational(3, 4);
  o.fixed = {"ramp"};
  StabilityReport r;
  {
    Fault f("segv");
    r = stability(read_scene(packoracle::test::fixture("settle/ramp.json")), o);
  }
  CHECK(r.verdict == StabilityVerdict::undecided);
  CHECK(r.reason.find("signal 11") != std::string::npos);
  REQUIRE(r.stone_verdicts.size() == 1);
  CHECK(r.stone_verdicts[0].verdict == StabilityVerdict::undecided);
  CHECK(r.stone_verdicts[0].reason.find("signal 11") != std::string::npos);
  CHECK(no_child_left());
}
