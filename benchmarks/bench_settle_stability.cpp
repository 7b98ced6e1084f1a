// bench_settle_stability — settle + stability on piles of 16, 60 and (by repetition) 240 stones, with
// a GLPK float LP as the peer of the exact QSopt_ex LP (issue #10 "Benchmarks"; docs/benchmarks.md).
// Piles: the stack scenes of bench_certify3d (benchmarks/stack_scene.hpp); epfl240 = the 60 EPFL
// stones four times (12 columns). Per pile: exact settle (rounds, time per round), exact stability
// (LP rows × columns, QSopt_ex solve s, verdict, per-stone verdicts), and GLPK (double simplex on the
// same slack rewrite, feasible iff its optimum ≤ 1e-9 — the peer's tolerance, not the oracle's) on
// the pile LPs and on every stone's local LPs: how often its verdict differs from the exact one.
//
// Usage: bench_settle_stability [--data DIR] [--friction MU] [--only NAME]
#if __has_include(<glpk.h>) && defined(PACKORACLE_HAVE_GLPK)
#include <glpk.h>
#define HAVE_GLPK 1
#endif

#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "benchmarks/stack_scene.hpp"
#include "packoracle/settle3d.hpp"
#include "packoracle/stability3d.hpp"
#include "src/pack3d/stability_lp.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secs(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

#ifdef HAVE_GLPK
// min Σ(s⁺ + s⁻) s.t. A λ + s⁺ − s⁻ = b in doubles; returns "feasible" iff the optimum ≤ 1e-9.
bool glpk_feasible(const detail3d::EquilibriumLp& lp, double& seconds) {
  const auto t0 = Clock::now();
  glp_prob* p = glp_create_prob();
  glp_set_obj_dir(p, GLP_MIN);
  const int m = static_cast<int>(lp.rows), n = static_cast<int>(lp.cols);
  glp_add_rows(p, m);
  for (int r = 0; r < m; ++r) glp_set_row_bnds(p, r + 1, GLP_FX, to_double(lp.b[r]), to_double(lp.b[r]));
  glp_add_cols(p, n + 2 * m);
  for (int c = 1; c <= n + 2 * m; ++c) glp_set_col_bnds(p, c, GLP_LO, 0, 0), glp_set_obj_coef(p, c, c > n ? 1 : 0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  for (const auto& e : lp.entries) ia.push_back(static_cast<int>(e.row) + 1), ja.push_back(static_cast<int>(e.col) + 1), ar.push_back(to_double(e.value));
  for (int r = 0; r < m; ++r) {
    ia.push_back(r + 1), ja.push_back(n + 1 + r), ar.push_back(1);
    ia.push_back(r + 1), ja.push_back(n + m + 1 + r), ar.push_back(-1);
  }
  glp_load_matrix(p, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  glp_simplex(p, &parm);
  const bool feasible = glp_get_status(p) == GLP_OPT && glp_get_obj_val(p) <= 1e-9;
  glp_delete_prob(p);
  seconds += secs(t0, Clock::now());
  return feasible;
}

StabilityVerdict glpk_verdict(const StabilityReport& rep, const StabilityOptions& o, std::optional<std::size_t> stone, double& s) {
  if (glpk_feasible(detail3d::equilibrium_lp(rep, o, false, stone), s)) return StabilityVerdict::admissible;
  if (!glpk_feasible(detail3d::equilibrium_lp(rep, o, true, stone), s)) return StabilityVerdict::not_admissible;
  return StabilityVerdict::undecided;
}
#endif

void run(const std::string& name, const std::vector<std::string>& files, int cols, const Rational& lift, const Rational& wall,
         std::size_t copies, const Rational& mu) {
  if (files.empty()) {
    std::cout << name << ": data not found, skipped\n";
    return;
  }
  Scene scene = read_scene_json(parse_json_exact(bench::stack_scene_json(files, cols, lift, wall, copies), name), "");
  const auto t0 = Clock::now();
  const SettleReport sr = settle(scene);
  const auto t1 = Clock::now();
  StabilityOptions o;
  o.friction = mu;
  const StabilityReport rep = stability(scene, o);
  const auto t2 = Clock::now();
  std::size_t adm = 0, nadm = 0, und = 0;
  for (const StoneVerdict& v : rep.stone_verdicts)
    adm += v.verdict == StabilityVerdict::admissible, nadm += v.verdict == StabilityVerdict::not_admissible,
        und += v.verdict == StabilityVerdict::undecided;
  std::ostringstream g;
#ifdef HAVE_GLPK
  double gs = 0;
  const StabilityVerdict pile = glpk_verdict(rep, o, std::nullopt, gs);
  std::size_t disagree = 0;
  for (std::size_t k = 0; k < rep.free_stones.size(); ++k)
    disagree += glpk_verdict(rep, o, rep.free_stones[k], gs) != rep.stone_verdicts[k].verdict;
  g << to_string(pile) << (pile == rep.verdict ? " (agrees)" : " (DISAGREES)") << " | " << disagree << " / " << rep.free_stones.size()
    << " | " << std::setprecision(3) << gs;
#else
  g << "GLPK absent | - | -";
#endif
  std::cout << std::setprecision(3) << "| " << name << " | " << scene.stones.size() << " | " << sr.rounds << " | "
            << secs(t0, t1) << " (" << secs(t0, t1) / static_cast<double>(sr.rounds) << " per round) | " << rep.contacts.size() << " | "
            << rep.rows << " × " << rep.columns << " | " << rep.inscribed.seconds << " / " << rep.circumscribed.seconds << " | "
            << secs(t1, t2) << " | " << to_string(rep.verdict) << " | " << adm << " / " << nadm << " / " << und << " | " << g.str()
            << " |" << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT, only;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  Rational mu = parse_exact("0.6");
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--friction") && i + 1 < argc) mu = parse_exact(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else {
      std::cerr << "usage: bench_settle_stability [--data DIR] [--friction MU] [--only NAME]\n";
      return 2;
    }
  }
  std::cout << "| pile | stones | settle rounds | settle s | contacts | LP rows × cols | QSopt_ex s (inscribed / circumscribed) "
               "| stability s (incl. per-stone LPs) | exact verdict | stones adm / not / undecided | GLPK pile verdict | GLPK per-stone "
               "disagreements | GLPK s (all LPs) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto eth = bench::objs(fs::path(data) / "eth1100_subset", 16);
  const auto epfl = bench::objs(fs::path(data) / "stones3d/epfl_stonepacking3d_ex19", 60);
  if (only.empty() || only == "eth16") run("eth16 stack", eth, 4, parse_exact("0.05"), 4, 1, mu);
  if (only.empty() || only == "epfl60") run("epfl60 stack", epfl, 6, parse_exact("0.5"), 60, 1, mu);
  if (only.empty() || only == "epfl240") run("epfl240 stack (60 × 4)", epfl, 12, parse_exact("0.5"), 60, 4, mu);
  return 0;
}
