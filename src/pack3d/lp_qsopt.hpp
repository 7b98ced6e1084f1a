// Private: the one wrapper of the exact LP solver QSopt_ex (issue #10; docs/stability.md §LP).
// Number model: exact rationals in and out. The solver's answers are NOT trusted: stability.cpp
// re-verifies every λ and every Farkas vector exactly.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "packoracle/rational.hpp"

namespace packoracle::detail3d {

struct SparseEntry {
  std::size_t row, col;
  Rational value;
};

struct FeasibilityResult {
  enum class Status { feasible, infeasible, limit } status = Status::limit;
  std::vector<Rational> x;  // feasible: λ ≥ 0 with A λ = b; infeasible: the λ part of the optimum
  std::vector<Rational> y;  // infeasible: Aᵀ y ≤ 0 and bᵀ y > 0 (Farkas)
  Rational objective;       // optimum of the slack rewrite (0 iff feasible)
  double seconds = 0;
  std::string note;         // limit: why (time limit, solver status, the solver process died ...)
  // limit with a non-optimal solver status: x and y hold the solver's last (unchecked) candidates
};

// Is {λ ≥ 0 : A λ = b} nonempty? Solved as the always-feasible rewrite
//   min Σ (s⁺ + s⁻)  s.t.  A λ + s⁺ − s⁻ = b,  λ, s⁺, s⁻ ≥ 0
// (optimum 0: λ; optimum > 0: the optimal dual y is a Farkas vector). `entries` column-major or not.
// The solve runs in a forked child process (QSopt_ex owns GMP's allocator there; the caller's is never
// touched): a child that dies, or outlives time_limit_seconds or the thread's limits::BudgetScope
// deadline, is killed and gives Status::limit with a note. Thread-safe (one child per call).
FeasibilityResult lp_feasibility(std::size_t rows, std::size_t cols, const std::vector<SparseEntry>& entries,
                                 const std::vector<Rational>& b, double time_limit_seconds = 0);

}  // namespace packoracle::detail3d
