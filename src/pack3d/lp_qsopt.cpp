// QSopt_ex wrapper (issue #10). Pitfalls handled here: arrays come from its own allocator and are
// sized columns + rows; its headers use an EXIT macro they do not define; QSexactStart is called once
// and would replace GMP's allocator (restored at once).
#include "src/pack3d/lp_qsopt.hpp"

#include <gmp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "packoracle/error.hpp"

#ifndef EXIT
#define EXIT(cond, ...)                  \
  do {                                   \
    if (cond) {                          \
      std::fprintf(stderr, __VA_ARGS__); \
      std::abort();                      \
    }                                    \
  } while (0)
#endif
extern "C" {
#include <qsopt_ex/QSopt_ex.h>
}

namespace packoracle::detail3d {

namespace {
std::mutex g_mutex;  // QSopt_ex keeps global state: one solve at a time
bool g_started = false;
struct Alloc {
  void* (*a)(size_t);
  void* (*r)(void*, size_t, size_t);
  void (*f)(void*, size_t);
  void get() { mp_get_memory_functions(&a, &r, &f); }
  void set() const { mp_set_memory_functions(a, r, f); }
};
Alloc g_gmp, g_qs;  // GMP's own allocator and the one QSexactStart installs
}  // namespace

FeasibilityResult lp_feasibility(std::size_t rows, std::size_t cols, const std::vector<SparseEntry>& entries,
                                 const std::vector<Rational>& b, double time_limit_seconds) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_started) {
    // QSexactStart installs its own GMP allocator (not thread-safe, and our numbers allocated
    // before it would be freed by it): GMP's own allocator is restored at once.
    g_gmp.get();
    QSexactStart();
    g_qs.get();
    g_gmp.set();
    g_started = true;
  }
  const auto t0 = std::chrono::steady_clock::now();
  FeasibilityResult res;
  mpq_QSprob p = mpq_QScreate_prob("stability", QS_MIN);
  if (!p) {
    g_gmp.set();
    throw Error(ErrorCode::internal, "QSopt_ex: cannot create a problem");
  }
  struct Free {
    mpq_QSprob p;
    ~Free() {
      if (p) mpq_QSfree_prob(p);
    }
  } guard{p};
  mpq_t zero, one, inf, v;
  mpq_init(zero), mpq_init(one), mpq_init(inf), mpq_init(v);
  mpq_set_ui(one, 1, 1);
  mpq_set(inf, mpq_ILL_MAXDOUBLE);
  for (std::size_t r = 0; r < rows; ++r) {
    mpq_set(v, b[r].get_mpq_t());
    mpq_QSnew_row(p, v, 'E', nullptr);
  }
  std::vector<std::vector<std::pair<int, const Rational*>>> colv(cols);
  for (const SparseEntry& e : entries)
    if (sgn(e.value) != 0) colv[e.col].emplace_back(static_cast<int>(e.row), &e.value);
  for (std::size_t c = 0; c < cols; ++c) {
    std::vector<int> ind;
    const std::size_t k = colv[c].size();
    mpq_t* val = mpq_EGlpNumAllocArray(k + 1);
    for (std::size_t i = 0; i < k; ++i) ind.push_back(colv[c][i].first), mpq_set(val[i], colv[c][i].second->get_mpq_t());
    mpq_QSadd_col(p, static_cast<int>(k), ind.data(), val, zero, zero, inf, nullptr);
    mpq_EGlpNumFreeArray(val);
  }
  for (std::size_t r = 0; r < rows; ++r)
    for (int sg = 1; sg >= -1; sg -= 2) {
      int i = static_cast<int>(r);
      mpq_t* val = mpq_EGlpNumAllocArray(1);
      mpq_set_si(val[0], sg, 1);
      mpq_QSadd_col(p, 1, &i, val, one, zero, inf, nullptr);
      mpq_EGlpNumFreeArray(val);
    }
  if (time_limit_seconds > 0) {
    mpq_t tl;
    mpq_init(tl);
    mpq_set_d(tl, time_limit_seconds);
    mpq_QSset_param_EGlpNum(p, QS_PARAM_SIMPLEX_MAX_TIME, tl);
    mpq_clear(tl);
  }
  const int nc = mpq_QSget_colcount(p), nr = mpq_QSget_rowcount(p);
  mpq_t* x = mpq_EGlpNumAllocArray(nc + nr);
  mpq_t* y = mpq_EGlpNumAllocArray(nc + nr);
  int status = 0;
  const int rc = QSexact_solver(p, x, y, nullptr, PRIMAL_SIMPLEX, &status);
  if (rc == 0 && status == QS_LP_OPTIMAL) {
    mpq_QSget_objval(p, &v);
    res.objective = Rational(v);
    if (sgn(res.objective) == 0) {
      res.status = FeasibilityResult::Status::feasible;
      for (std::size_t c = 0; c < cols; ++c) res.x.emplace_back(x[c]);
    } else {
      res.status = FeasibilityResult::Status::infeasible;
      for (std::size_t r = 0; r < rows; ++r) res.y.emplace_back(y[r]);
    }
  }
  mpq_EGlpNumFreeArray(x);
  mpq_EGlpNumFreeArray(y);
  mpq_clear(zero), mpq_clear(one), mpq_clear(inf), mpq_clear(v);
  mpq_QSfree_prob(p);
  guard.p = nullptr;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace packoracle::detail3d
