// QSopt_ex wrapper (issue #10). Pitfalls handled here: arrays come from its own allocator and are
// sized columns + rows; its headers use an EXIT macro they do not define; QSexactStart replaces GMP's
// allocator (mp_set_memory_functions) with one that is not thread-safe and cannot free numbers GMP
// allocated before it. So every solve runs in a forked, single-threaded child: the child calls
// QSexactStart (its allocator stays for the child's whole life), solves, writes the answer as text
// ("p/q" decimal strings) to a pipe and _exit()s; the parent, whose GMP allocator (the counted one of
// src/core/resource_limits.cpp) is never touched, parses it. The answer is re-verified by the caller.
#include "src/pack3d/lp_qsopt.hpp"

#include <fcntl.h>
#include <gmp.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string_view>

#include "packoracle/error.hpp"
#include "packoracle/resource_limits.hpp"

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

// Column c of A: row indices and values (built by the parent before the fork).
struct Columns {
  std::vector<std::vector<int>> ind;
  std::vector<std::vector<const Rational*>> val;
};

// ---- child side: only QSopt_ex / GMP (its allocator), write(2) and _exit --------------------------
void put(int fd, const char* s, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, s, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) _exit(3);
    s += w, n -= static_cast<std::size_t>(w);
  }
}
void put(int fd, const char* s) { put(fd, s, std::strlen(s)); }
void put_q(int fd, const mpq_t q) {
  char* s = mpq_get_str(nullptr, 10, q);  // allocated by QSopt_ex's GMP allocator: never freed
  put(fd, s);
  put(fd, "\n");
}

// The slack rewrite as a QSopt_ex problem (child only; after QSexactStart). nullptr on failure.
mpq_QSprob build_problem(std::size_t rows, const Columns& cols, const std::vector<Rational>& b, double time_limit_seconds) {
  mpq_QSprob p = mpq_QScreate_prob("stability", QS_MIN);
  if (!p) return nullptr;
  mpq_t zero, one, inf, v;
  mpq_init(zero), mpq_init(one), mpq_init(inf), mpq_init(v);
  mpq_set_ui(one, 1, 1);
  mpq_set(inf, mpq_ILL_MAXDOUBLE);
  for (std::size_t r = 0; r < rows; ++r) {
    mpq_set(v, b[r].get_mpq_t());
    mpq_QSnew_row(p, v, 'E', nullptr);
  }
  for (std::size_t c = 0; c < cols.ind.size(); ++c) {
    const std::size_t k = cols.ind[c].size();
    mpq_t* val = mpq_EGlpNumAllocArray(k + 1);
    for (std::size_t i = 0; i < k; ++i) mpq_set(val[i], cols.val[c][i]->get_mpq_t());
    mpq_QSadd_col(p, static_cast<int>(k), const_cast<int*>(cols.ind[c].data()), val, zero, zero, inf, nullptr);
  }
  for (std::size_t r = 0; r < rows; ++r)
    for (int sg = 1; sg >= -1; sg -= 2) {
      int i = static_cast<int>(r);
      mpq_t* val = mpq_EGlpNumAllocArray(1);
      mpq_set_si(val[0], sg, 1);
      mpq_QSadd_col(p, 1, &i, val, one, zero, inf, nullptr);
    }
  if (time_limit_seconds > 0) {
    mpq_set_d(v, time_limit_seconds);
    mpq_QSset_param_EGlpNum(p, QS_PARAM_SIMPLEX_MAX_TIME, v);
  }
  return p;
}

// Protocol (one token per line): ("optimal" | "status" CODE) OBJ n x_1..x_n m y_1..y_m "end"  |  "error" RC.
[[noreturn]] void child_solve(int fd, std::size_t rows, const Columns& cols, const std::vector<Rational>& b,
                              double time_limit_seconds) {
  // Test-only fault injection (tests/geom3d/test_lp_child.cpp; docs/stability.md §solver process):
  // the parent must turn each of these into a typed undecided LP, never a hang or a crash.
  if (const char* f = std::getenv("PACKORACLE_TEST_LP_FAULT")) {
    const std::string_view k(f);
    if (k == "abort") std::abort();
    if (k == "segv") std::signal(SIGSEGV, SIG_DFL), ::raise(SIGSEGV);  // default action: ASan's handler would exit 86
    if (k == "exit") _exit(9);
    if (k == "garbage") put(fd, "optimal 1/0x 7\n"), _exit(0);
    if (k == "truncated") put(fd, "optimal 0 3 1 2\n"), _exit(0);
    if (k == "silent") _exit(0);
    if (k == "hang")
      for (;;) ::pause();
  }
  QSexactStart();
  mpq_QSprob p = build_problem(rows, cols, b, time_limit_seconds);
  if (!p) put(fd, "error create\n"), _exit(0);
  mpq_t v;
  mpq_init(v);
  const int nc = mpq_QSget_colcount(p), nr = mpq_QSget_rowcount(p);
  mpq_t* x = mpq_EGlpNumAllocArray(nc + nr);
  mpq_t* y = mpq_EGlpNumAllocArray(nc + nr);
  int status = 0;
  int rc = QSexact_solver(p, x, y, nullptr, PRIMAL_SIMPLEX, &status);
  if (rc == 0 && status != QS_LP_OPTIMAL) {
    // QSexact_solver's re-test rejects some bases it solved exactly (status 6 after escalating to
    // thousands of bits on 6-row LPs): fall back to QSopt_ex's all-rational primal simplex on a
    // fresh copy (the failed solve leaves its problem marked modified).
    mpq_QSprob q = build_problem(rows, cols, b, time_limit_seconds);
    if (!q) put(fd, "error create\n"), _exit(0);
    p = q;
    rc = mpq_QSopt_primal(p, &status);
    if (rc == 0 && status == QS_LP_OPTIMAL) rc = mpq_QSget_x_array(p, x) | mpq_QSget_pi_array(p, y);
  }
  char line[64];
  if (rc != 0) {
    std::snprintf(line, sizeof line, "error %d\n", rc);
    put(fd, line);
  } else {
    // Not optimal (QSopt_ex's rational re-test can reject a basis it solved exactly, status 6 =
    // unsolved): its last x / y are still sent as candidates; the caller's exact verifier decides.
    if (status == QS_LP_OPTIMAL && mpq_QSget_objval(p, &v) == 0) {
      put(fd, "optimal\n");
    } else {
      std::snprintf(line, sizeof line, "status %d\n", status == QS_LP_OPTIMAL ? -1 : status);
      put(fd, line);
      mpq_set_ui(v, 0, 1);
    }
    put_q(fd, v);
    std::snprintf(line, sizeof line, "%zu\n", cols.ind.size());
    put(fd, line);
    for (std::size_t c = 0; c < cols.ind.size(); ++c) put_q(fd, x[c]);
    std::snprintf(line, sizeof line, "%zu\n", rows);
    put(fd, line);
    for (std::size_t r = 0; r < rows; ++r) put_q(fd, y[r]);
    put(fd, "end\n");
  }
  ::close(fd);
  _exit(0);  // no destructors, no atexit, no stdio flush: the process image is thrown away
}

// ---- parent side ---------------------------------------------------------------------------------
struct Child {
  pid_t pid = -1;
  int fd = -1;
  int wait_status = 0;
  bool reaped = false;
  void kill_and_reap() {
    if (pid > 0 && !reaped) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &wait_status, 0) < 0 && errno == EINTR) {
      }
      reaped = true;
    }
  }
  ~Child() {
    if (fd >= 0) ::close(fd);
    kill_and_reap();
  }
};

Rational parse_q(std::istream& in) {
  std::string s;
  if (!(in >> s)) throw Error(ErrorCode::internal, "QSopt_ex child: truncated answer");
  Rational q;
  if (q.set_str(s, 10) != 0) throw Error(ErrorCode::internal, "QSopt_ex child: bad number '" + s + "'");
  q.canonicalize();
  return q;
}

// Parses the child's text; the caller has checked that the child exited normally.
void parse_answer(const std::string& text, std::size_t rows, std::size_t cols, FeasibilityResult& res) {
  std::istringstream in(text);
  std::string tag, code;
  in >> tag;
  if (tag == "error") {
    in >> code;
    res.note = "QSopt_ex: error " + code;
    return;
  }
  if (tag == "status") in >> code;
  else if (tag != "optimal") throw Error(ErrorCode::internal, "QSopt_ex child: unexpected answer '" + tag + "'");
  const Rational obj = parse_q(in);
  std::size_t n = 0, m = 0;
  in >> n;
  if (n != cols) throw Error(ErrorCode::internal, "QSopt_ex child: wrong column count");
  std::vector<Rational> x(n);
  for (Rational& q : x) q = parse_q(in);
  in >> m;
  if (m != rows) throw Error(ErrorCode::internal, "QSopt_ex child: wrong row count");
  std::vector<Rational> y(m);
  for (Rational& q : y) q = parse_q(in);
  std::string end;
  in >> end;
  if (end != "end") throw Error(ErrorCode::internal, "QSopt_ex child: truncated answer");
  if (tag == "status") {  // candidates only (Status::limit): the caller may verify them exactly
    res.note = "QSopt_ex: no optimum (status " + code + ")";
    res.x = std::move(x), res.y = std::move(y);
    return;
  }
  res.objective = obj;
  if (sgn(obj) == 0) {
    res.status = FeasibilityResult::Status::feasible;
    res.x = std::move(x);
  } else {
    res.status = FeasibilityResult::Status::infeasible;
    res.x = std::move(x);  // the optimal λ part too: a block-diagonal LP's zero-slack blocks are feasible
    res.y = std::move(y);
  }
}

std::string describe(int st) {
  if (WIFSIGNALED(st)) return std::string("the QSopt_ex process died (signal ") + std::to_string(WTERMSIG(st)) + ", " + strsignal(WTERMSIG(st)) + ")";
  if (WIFEXITED(st) && WEXITSTATUS(st) != 0) return "the QSopt_ex process exited with status " + std::to_string(WEXITSTATUS(st));
  return "";
}

}  // namespace

FeasibilityResult lp_feasibility(std::size_t rows, std::size_t cols, const std::vector<SparseEntry>& entries,
                                 const std::vector<Rational>& b, double time_limit_seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  FeasibilityResult res;
  Columns cv;  // built before the fork: the child allocates nothing with the parent's allocators
  cv.ind.resize(cols), cv.val.resize(cols);
  for (const SparseEntry& e : entries)
    if (sgn(e.value) != 0) cv.ind[e.col].push_back(static_cast<int>(e.row)), cv.val[e.col].push_back(&e.value);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(ErrorCode::internal, std::string("pipe: ") + std::strerror(errno));
  Child ch;
  std::fflush(nullptr);  // nothing buffered twice
  ch.pid = ::fork();
  if (ch.pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw Error(ErrorCode::resource_limit, std::string("cannot start the LP solver process: ") + std::strerror(errno));
  }
  if (ch.pid == 0) {
    ::close(fds[0]);
    const int devnull = ::open("/dev/null", O_WRONLY);  // QSopt_ex's chatter must not reach our stdout
    if (devnull >= 0) ::dup2(devnull, 1);
    ::signal(SIGPIPE, SIG_DFL);
    child_solve(fds[1], rows, cv, b, time_limit_seconds);
  }
  ::close(fds[1]);
  ch.fd = fds[0];
  // Read until EOF, polling the deadlines: --time-limit (with 1 s grace for QSopt_ex's own limit) and
  // the thread's input budget (limits::checkpoint throws LimitExceeded; ~Child kills the child).
  const double kill_after = time_limit_seconds > 0 ? time_limit_seconds + 1 : 0;
  std::string text;
  char buf[1 << 16];
  for (;;) {
    limits::checkpoint();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (kill_after > 0 && elapsed > kill_after) {
      ch.kill_and_reap();
      res.note = "LP time limit reached (solver process killed)";
      res.seconds = elapsed;
      return res;
    }
    pollfd pf{ch.fd, POLLIN, 0};
    const int pr = ::poll(&pf, 1, 50);
    if (pr < 0 && errno != EINTR) throw Error(ErrorCode::internal, std::string("poll: ") + std::strerror(errno));
    if (pr <= 0) continue;
    const ssize_t n = ::read(ch.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  while (::waitpid(ch.pid, &ch.wait_status, 0) < 0 && errno == EINTR) {
  }
  ch.reaped = true;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string died = describe(ch.wait_status);
  if (!died.empty()) {
    res.note = died;
    return res;
  }
  try {
    parse_answer(text, rows, cols, res);
  } catch (const Error& e) {  // an unreadable answer is no answer: undecided, never a crash
    res = FeasibilityResult{};
    res.note = e.message();
  }
  if (res.status == FeasibilityResult::Status::limit && time_limit_seconds > 0 && res.seconds >= time_limit_seconds)
    res.note = "LP time limit reached (" + res.note + ")";
  return res;
}

}  // namespace packoracle::detail3d
