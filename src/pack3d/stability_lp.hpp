// Private: the equilibrium systems of `stability` (issue #10; docs/stability.md §LP), exposed for the
// float peer benchmark (benchmarks/bench_settle_stability.cpp, GLPK) only. Number model: exact rationals.
#pragma once
#include <optional>

#include "packoracle/stability3d.hpp"
#include "src/pack3d/lp_qsopt.hpp"

namespace packoracle::detail3d {

struct EquilibriumLp {
  std::size_t rows = 0, cols = 0;
  std::vector<SparseEntry> entries;
  std::vector<Rational> b;
};

// A λ = b, λ ≥ 0 of the report's pile (every free stone's rows) or, with `stone`, of that free stone's
// local LP (the others fixed), with the inscribed or circumscribed pyramids of `opt` — the same
// systems stability() solved.
EquilibriumLp equilibrium_lp(const StabilityReport& rep, const StabilityOptions& opt, bool circumscribed,
                             std::optional<std::size_t> stone = std::nullopt);

}  // namespace packoracle::detail3d
