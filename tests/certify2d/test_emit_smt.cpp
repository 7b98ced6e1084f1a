// Tests for the SMT-LIB2 layout certificate (issue #5, `certify --emit-smt`): emitted files are
// run through z3 (and cvc5 when installed): unsat exactly for feasible layouts. The verdicts are
// cross-checked against the direct exact predicates (interiors_overlap, contains).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <unistd.h>

#include "packoracle/certify2d.hpp"
#include "packoracle/emit_smt.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::P;
using packoracle::test::rect;

namespace {

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// Runs `tool` on the problem and returns its first output line ("sat" / "unsat" / ...), or
// nullopt when the tool is not installed.
std::optional<std::string> solve(const std::string& smt, const std::string& tool = "z3") {
  if (!have(tool.c_str())) return std::nullopt;
  static int counter = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("packoracle_emit_smt_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".smt2");
  { std::ofstream(path) << smt; }
  const std::string cmd = tool == "z3" ? "z3 -T:30 " + path.string() + " 2>&1"
                                       : "cvc5 --tlimit=30000 " + path.string() + " 2>&1";
  std::string line;
  if (FILE* f = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, f)) line = buf;
    while (std::fgets(buf, sizeof buf, f)) {}
    ::pclose(f);
  }
  std::filesystem::remove(path);
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

// The verdict of both solvers (they must agree); "skip" when z3 is missing.
std::string verdict(const Polygon& container, const std::vector<Polygon>& items) {
  const std::string smt = emit_smt_layout(container, items);
  auto z3 = solve(smt, "z3");
  if (!z3) return "skip";
  if (auto cvc5 = solve(smt, "cvc5")) CHECK(*cvc5 == *z3);
  else ::packoracle::test::note_skip("cvc5 not installed: SMT cross-check skipped");
  return *z3;
}

#define REQUIRE_VERDICT(container, items, expected)                      \
  do {                                                                   \
    const std::string v_ = verdict(container, items);                    \
    if (v_ == "skip") PACKORACLE_SKIP("z3 not installed: SMT check skipped"); \
    CHECK(v_ == expected);                                               \
  } while (0)

Polygon poly(Ring outer, std::vector<Ring> holes = {}) { return make_polygon(std::move(outer), std::move(holes)); }
Polygon L_sheet() { return poly({P(0, 0), P(10, 0), P(10, 4), P(4, 4), P(4, 10), P(0, 10)}); }

}  // namespace

TEST_CASE("emit_smt: touching squares are feasible, overlap by 1/1000 is not", "[smt]") {
  const Polygon c = rect(0, 0, 3, 1);
  REQUIRE_VERDICT(c, (std::vector<Polygon>{rect(0, 0, 1, 1), rect(1, 0, 2, 1)}), "unsat");
  const Polygon shifted = translated(rect(1, 0, 2, 1), P("-1/1000", "0"));
  REQUIRE_VERDICT(c, (std::vector<Polygon>{rect(0, 0, 1, 1), shifted}), "sat");
  // stacked: a shared horizontal edge (inside the slabs, not on a slab line)
  REQUIRE_VERDICT(rect(0, 0, 1, 2), (std::vector<Polygon>{rect(0, 0, 1, 1), rect(0, 1, 1, 2)}), "unsat");
  REQUIRE_VERDICT(rect(0, 0, 1, 2), (std::vector<Polygon>{rect(0, 0, 1, 1), translated(rect(0, 1, 1, 2), P("0", "-1/1000"))}), "sat");
  // corner contact only
  REQUIRE_VERDICT(rect(0, 0, 2, 2), (std::vector<Polygon>{rect(0, 0, 1, 1), rect(1, 1, 2, 2)}), "unsat");
}

TEST_CASE("emit_smt: item in a hole of another item of exactly its size", "[smt]") {
  const Polygon frame = poly({P(0, 0), P(3, 0), P(3, 3), P(0, 3)}, {{P(1, 1), P(2, 1), P(2, 2), P(1, 2)}});
  const Polygon c = rect(0, 0, 3, 3);
  REQUIRE_VERDICT(c, (std::vector<Polygon>{frame, rect(1, 1, 2, 2)}), "unsat");
  // the same item a hair too far right overlaps the frame
  REQUIRE_VERDICT(c, (std::vector<Polygon>{frame, translated(rect(1, 1, 2, 2), P("1/1000", "0"))}), "sat");
  // a hole-shaped triangle in a triangular hole (slanted shared edges)
  const Polygon tframe = poly({P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {{P(1, 1), P(3, 3), P(3, 1)}});
  REQUIRE_VERDICT(rect(0, 0, 4, 4), (std::vector<Polygon>{tframe, poly({P(1, 1), P(3, 1), P(3, 3)})}), "unsat");
}

TEST_CASE("emit_smt: non-convex container", "[smt]") {
  const Polygon L = L_sheet();
  // square sticking into the notch of the L
  REQUIRE_VERDICT(L, (std::vector<Polygon>{rect(3, 3, 5, 5)}), "sat");
  // square touching the re-entrant corner from inside
  REQUIRE_VERDICT(L, (std::vector<Polygon>{rect(2, 2, 4, 4)}), "unsat");
  // the hull-vertex IFP counterexample (proofs/smt/hull_ifp_concave_counterexample.smt2): all
  // vertices of "diag" + (2,8) lie in the L, the item crosses the notch
  const Polygon diag = translated(poly({P("0", "0"), P("6.2", "-6.2"), P("6.4", "-6.0"), P("0.2", "0.2")}), P(2, 8));
  REQUIRE_VERDICT(L, (std::vector<Polygon>{diag}), "sat");
  // item equal to the container
  REQUIRE_VERDICT(L, (std::vector<Polygon>{L_sheet()}), "unsat");
}

TEST_CASE("emit_smt: container with a hole", "[smt]") {
  const Polygon c = poly({P(0, 0), P(6, 0), P(6, 6), P(0, 6)}, {{P(2, 2), P(2, 4), P(4, 4), P(4, 2)}});
  REQUIRE_VERDICT(c, (std::vector<Polygon>{rect(0, 0, 2, 6), rect(2, 0, 6, 2)}), "unsat");  // touching the hole
  REQUIRE_VERDICT(c, (std::vector<Polygon>{rect(1, 1, 3, 3)}), "sat");                     // over the hole
}

TEST_CASE("emit_smt: output form, determinism and the item limit", "[smt]") {
  const std::vector<Polygon> items{translated(rect(0, 0, 1, 1), P("-1/3", "1/7"))};
  const std::string a = emit_smt_layout(rect(-1, 0, 2, 2), items);
  CHECK(a == emit_smt_layout(rect(-1, 0, 2, 2), items));
  CHECK(a.find("(set-logic QF_LRA)") != std::string::npos);
  CHECK(a.find("(check-sat)") != std::string::npos);
  CHECK(a.find("(- (/ 1 3))") != std::string::npos);  // the slab bound x = -1/3
  CHECK(a.find("(/ 2 3)") != std::string::npos);      // the slab bound x = 2/3
  CHECK(a.find("0.") == std::string::npos);           // no decimals / floats
  std::vector<Polygon> many(kMaxSmtLayoutItems, rect(0, 0, 1, 1));
  CHECK_NOTHROW(emit_smt_layout(rect(0, 0, 1, 1), many));
  many.push_back(rect(0, 0, 1, 1));
  try {
    emit_smt_layout(rect(0, 0, 1, 1), many);
    FAIL("more than 20 items accepted");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::invalid_argument);
  }
  // no items: trivially feasible
  REQUIRE_VERDICT(rect(0, 0, 1, 1), std::vector<Polygon>{}, "unsat");
}

// Cross-check against the direct exact predicates on random small layouts on a coarse grid
// (so that touching, shared edges and vertex contacts are frequent). Fixed seed.
TEST_CASE("emit_smt: verdicts equal interiors_overlap/contains on random layouts", "[smt]") {
  if (!have("z3")) PACKORACLE_SKIP("z3 not installed: SMT check skipped");
  std::mt19937 rng(20261213);
  auto coord = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const std::vector<Polygon> containers{rect(0, 0, 4, 4), L_sheet(),
                                        poly({P(0, 0), P(6, 0), P(6, 6), P(0, 6)}, {{P(2, 2), P(2, 4), P(4, 4), P(4, 2)}})};
  int feasible = 0, infeasible = 0;
  for (int round = 0; round < 36; ++round) {
    const Polygon& c = containers[round % containers.size()];
    std::vector<Polygon> items;
    const int n = 1 + coord(0, 2);
    for (int k = 0; k < n; ++k) {
      const int x = coord(0, 5), y = coord(0, 5);
      Polygon p = (coord(0, 1) == 0) ? rect(x, y, x + coord(1, 2), y + coord(1, 2))
                                     : poly({P(x, y), P(x + 2, y), P(x, y + 2)});
      items.push_back(rotated_quarter_turns(p, 0));
    }
    bool ok = true;
    for (std::size_t i = 0; i < items.size() && ok; ++i) {
      if (!contains(c, items[i])) ok = false;
      for (std::size_t j = i + 1; j < items.size() && ok; ++j)
        if (interiors_overlap(items[i], items[j])) ok = false;
    }
    (ok ? feasible : infeasible)++;
    INFO("round " << round);
    CHECK(verdict(c, items) == (ok ? "unsat" : "sat"));
  }
  CHECK(feasible >= 3);
  CHECK(infeasible >= 3);
}

// Issue #14: the certificate of a certified layout (zones, demand, orientation included) is unsat
// exactly when certify says feasible, on random small layouts with zones and min_quality, wrong
// demand and disallowed orientations (fixed seed). Before, zones and demand were not encoded.
TEST_CASE("emit_smt_certificate: unsat iff the certify verdict is feasible", "[smt]") {
  if (!have("z3")) PACKORACLE_SKIP("z3 not installed: SMT check skipped");
  std::mt19937 rng(20261214);
  auto coord = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int feasible = 0, infeasible = 0, zone_fail = 0, count_fail = 0;
  for (int round = 0; round < 30; ++round) {
    certify::Layout L;
    L.format = "test";
    L.kind = certify::LayoutKind::sheet;
    certify::Container c;
    c.shape = rect(0, 0, 8, 8);
    c.is_rectangle = true;
    if (coord(0, 1)) c.zones.push_back({coord(1, 2), rect(5, 0, 8, 3)});
    L.containers.push_back(c);
    const int n = 1 + coord(0, 2);
    for (int k = 0; k < n; ++k) {
      certify::ItemType t;
      t.id = std::to_string(k);
      t.shape = coord(0, 1) ? rect(0, 0, 2, 1) : poly({P(0, 0), P(2, 0), P(0, 2)});
      t.demand = coord(0, 4) == 0 ? 2 : 1;  // sometimes a missing copy
      if (coord(0, 1)) t.min_quality = coord(1, 2);
      t.orientations = std::vector<Rational>{Rational(0), Rational(90)};
      L.items.push_back(t);
      certify::Placement pl;
      pl.item = k;
      pl.rotation_deg = coord(0, 5) == 0 ? 180 : 90 * coord(0, 1);  // sometimes not allowed
      // sequenced (y first, as gcc evaluated the arguments): argument order is unspecified, and clang
      // (the sanitizer build, issue #13) drew a different sequence of layouts
      const int ty = coord(0, 6), tx = coord(2, 6);
      pl.translation = P(tx, ty);
      L.placements.push_back(pl);
    }
    const certify::Report r = certify::certify(L, certify::Options{});
    if (r.verdict == certify::Verdict::feasible) ++feasible;
    else ++infeasible;
    zone_fail += r.zone_violations > 0;
    count_fail += r.demand_violations + r.orientation_violations > 0;
    const std::string smt = emit_smt_certificate(L, r);
    INFO("round " << round << ": " << certify::to_string(r.verdict));
    auto z3 = solve(smt, "z3");
    REQUIRE(z3);
    CHECK(*z3 == (r.verdict == certify::Verdict::feasible ? "unsat" : "sat"));
  }
  CHECK(feasible >= 3);
  CHECK(infeasible >= 3);
  CHECK(zone_fail >= 2);
  CHECK(count_fail >= 2);
}
