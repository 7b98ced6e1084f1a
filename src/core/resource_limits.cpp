// Memory accounting and per-input budgets (issue #13 "Resource limits that give an answer";
// design in include/packoracle/resource_limits.hpp and docs/robustness.md).
#include "packoracle/resource_limits.hpp"

#include <gmp.h>
#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>

namespace packoracle::limits {

namespace {

constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kFlush = std::int64_t(1) << 20;  // per-thread drift bound of live_bytes()

enum Reason : unsigned char { no_reason, process_memory, input_memory, input_time };

// Constant-initialised (no TLS guard): safe inside operator new on any thread, at any time.
struct ThreadState {
  std::int64_t net;          // counted bytes allocated minus freed by this thread
  std::int64_t pending;      // part of net not yet added to g_live
  std::int64_t budget_end;   // input budget: net above this is over (kNone = no budget)
  std::int64_t deadline_ns;  // input deadline on the steady clock (0 = none)
  std::uint64_t budget_bytes;
  double budget_seconds;
  std::uint32_t tick;        // counts down to the next clock read
  bool expired;              // the deadline has passed
  bool exempt;               // building a limit error / running the exit handler: never refuse
  unsigned char refused;     // Reason of the last refused allocation (for to_error) ...
  std::uint64_t refused_bytes;  // ... and the budget in force then (the scope may be gone)
  double refused_seconds;
  std::uint32_t no_refusal;  // depth of open NoRefusalScopes
  unsigned char deferred;    // Reason of an overrun granted inside one, thrown by checkpoint()
};
thread_local ThreadState t_state = {0, 0, kNone, 0, 0, 0.0, 0, false, false, no_reason, 0, 0.0, 0, no_reason};

std::atomic<std::int64_t> g_live{0}, g_peak{0};
std::atomic<std::uint64_t> g_limit{0};
std::atomic<bool> g_hit{false};
std::atomic<LimitExitHandler> g_handler{nullptr};
std::terminate_handler g_previous_terminate = nullptr;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void flush(ThreadState& t);

// Adds the thread's pending count to the process total when the thread ends.
struct FlushAtExit {
  ~FlushAtExit() { flush(t_state); }
};

void flush(ThreadState& t) {
  static thread_local FlushAtExit at_exit;  // registered on the first flush of each thread
  (void)at_exit;
  const std::int64_t d = t.pending;
  t.pending = 0;
  const std::int64_t now = g_live.fetch_add(d, std::memory_order_relaxed) + d;
  std::int64_t pk = g_peak.load(std::memory_order_relaxed);
  while (now > pk && !g_peak.compare_exchange_weak(pk, now, std::memory_order_relaxed)) {
  }
}

inline void charge(ThreadState& t, std::int64_t d) {
  t.net += d;
  t.pending += d;
  if (t.pending > kFlush || t.pending < -kFlush) flush(t);
}

inline std::int64_t process_live(const ThreadState& t) { return g_live.load(std::memory_order_relaxed) + t.pending; }

// Which limit `extra` more bytes would exceed (no_reason if none). Reads the clock every 1024 calls.
inline Reason over(ThreadState& t, std::int64_t extra) {
  if (t.exempt) return no_reason;
  if (t.net + extra > t.budget_end) return input_memory;
  if (t.deadline_ns != 0) {
    if (!t.expired && t.tick-- == 0) {
      t.tick = 1023;
      t.expired = now_ns() > t.deadline_ns;
    }
    if (t.expired) return input_time;
  }
  const std::uint64_t lim = g_limit.load(std::memory_order_relaxed);
  if (lim != 0 && process_live(t) + extra > static_cast<std::int64_t>(lim)) return process_memory;
  return no_reason;
}

[[noreturn]] void limit_exit(const char* reason) {
  t_state.exempt = true;
  g_limit.store(0, std::memory_order_relaxed);  // the handler may allocate to print its document
  g_hit.store(true);
  if (LimitExitHandler h = g_handler.load()) h(reason);
  std::fprintf(stderr, "packoracle: undecided: %s\n", reason);
  std::_Exit(static_cast<int>(ExitCode::undecided));
}

void on_terminate() {
  if (g_hit.load()) limit_exit("resource limit reached (an allocation was refused where no exception may pass)");
  if (g_previous_terminate) g_previous_terminate();
  std::abort();
}

// ---- allocation functions --------------------------------------------------------------------
// An overrun inside a NoRefusalScope: recorded for the next checkpoint(); far past the process
// limit the run ends here with its document (the bound GMP allocations have too).
void defer(ThreadState& t, Reason r, std::int64_t extra) {
  g_hit.store(true, std::memory_order_relaxed);
  if (r == process_memory && g_handler.load()) limit_exit("memory limit reached");  // the CLI: end now
  if (t.deferred == no_reason) t.deferred = r, t.refused_bytes = t.budget_bytes, t.refused_seconds = t.budget_seconds;
  const std::uint64_t lim = g_limit.load(std::memory_order_relaxed);
  if (lim != 0 && process_live(t) + extra > static_cast<std::int64_t>(lim + lim / 8))
    limit_exit("memory limit reached inside code that cannot be interrupted");
}

void* counted_new(std::size_t n, std::size_t align, bool nothrow) {
  ThreadState& t = t_state;
  for (;;) {
    if (const Reason r = over(t, static_cast<std::int64_t>(n)); r != no_reason && t.no_refusal > 0) {
      defer(t, r, static_cast<std::int64_t>(n));  // not exception-safe code: grant, record
    } else if (r != no_reason) {
      t.refused = r, t.refused_bytes = t.budget_bytes, t.refused_seconds = t.budget_seconds;
      g_hit.store(true, std::memory_order_relaxed);
      if (nothrow) return nullptr;
      // The process limit ends the run here, with its document: unwinding a refusal through CGAL is
      // not safe (an Arrangement_2 destructor crashed on SIGSEGV after one, nfp of 600-vertex stars).
      if (r == process_memory && g_handler.load()) limit_exit("memory limit reached");
      throw AllocationRefused();
    }
    void* p = nullptr;
    if (align <= alignof(std::max_align_t)) p = std::malloc(n ? n : 1);
    else if (posix_memalign(&p, align, n ? n : 1) != 0) p = nullptr;
    if (p) {
      charge(t, static_cast<std::int64_t>(malloc_usable_size(p)));
      return p;
    }
    std::new_handler h = std::get_new_handler();
    if (!h) {
      if (nothrow) return nullptr;
      throw std::bad_alloc();
    }
    h();
  }
}

void counted_delete(void* p) noexcept {
  if (!p) return;
  charge(t_state, -static_cast<std::int64_t>(malloc_usable_size(p)));
  std::free(p);
}

// GMP must not see a failure (its manual: a throw or longjmp from these "will have undefined
// results"), so an overrun is only flagged here (checkpoint() and operator new then refuse); far
// past the process limit, or when malloc fails, the process ends with its undecided document.
void gmp_check(ThreadState& t) {
  if (t.exempt) return;
  if (t.net > t.budget_end) g_hit.store(true, std::memory_order_relaxed);
  const std::uint64_t lim = g_limit.load(std::memory_order_relaxed);
  if (lim == 0) return;
  const std::int64_t live = process_live(t);
  if (live > static_cast<std::int64_t>(lim)) g_hit.store(true, std::memory_order_relaxed);
  if (live > static_cast<std::int64_t>(lim + lim / 8)) limit_exit("memory limit reached inside GMP");
}

void* gmp_alloc(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) limit_exit("out of memory (GMP allocation failed)");
  ThreadState& t = t_state;
  charge(t, static_cast<std::int64_t>(malloc_usable_size(p)));
  gmp_check(t);
  return p;
}

void* gmp_realloc(void* old, std::size_t, std::size_t n) {
  ThreadState& t = t_state;
  const std::int64_t before = old ? static_cast<std::int64_t>(malloc_usable_size(old)) : 0;
  void* p = std::realloc(old, n ? n : 1);
  if (!p) limit_exit("out of memory (GMP reallocation failed)");
  charge(t, static_cast<std::int64_t>(malloc_usable_size(p)) - before);
  gmp_check(t);
  return p;
}

void gmp_free(void* p, std::size_t) { counted_delete(p); }

// Installed before main; GMP blocks allocated earlier by its default (malloc) functions are freed
// here with free() too, so the two are compatible.
struct InstallGmpHooks {
  InstallGmpHooks() { mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free); }
} g_install_gmp_hooks;

std::string seconds_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

// ---- public API ------------------------------------------------------------------------------
void set_memory_limit(std::uint64_t bytes) { g_limit.store(bytes); }
std::uint64_t memory_limit() { return g_limit.load(); }

std::uint64_t physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  std::uint64_t m = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
  // a container's limit counts as the machine (cgroup v2, then v1; "max" = none)
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    unsigned long long v = 0;
    if (in >> v && v > 0 && (m == 0 || v < m)) m = v;
  }
  return m;
}

std::uint64_t default_memory_limit() {
  const std::uint64_t floor = std::uint64_t(256) << 20;
  const std::uint64_t half = physical_memory() / 2;
  return half > floor ? half : floor;
}

std::uint64_t parse_bytes(const std::string& text) {
  if (text == "none") return 0;
  auto bad = [&] { return Error(ErrorCode::invalid_argument, "BYTES needs an integer with an optional suffix K, M, G or T (e.g. 300M), or none; not '" + text + "'"); };
  std::size_t i = 0;
  std::uint64_t v = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    if (v > (std::numeric_limits<std::uint64_t>::max() - 9) / 10) throw bad();
    v = v * 10 + std::uint64_t(text[i] - '0');
  }
  if (i == 0) throw bad();
  const std::string suffix = text.substr(i);
  int shift = -1;
  const char* names[5][4] = {{"", "B", "", ""}, {"K", "KB", "KiB", "k"}, {"M", "MB", "MiB", "m"}, {"G", "GB", "GiB", "g"}, {"T", "TB", "TiB", "t"}};
  for (int s = 0; s < 5 && shift < 0; ++s)
    for (const char* n : names[s])
      if ((s == 0 && suffix.empty()) || (*n && suffix == n)) shift = 10 * s;
  if (shift < 0 || (shift > 0 && v > (std::numeric_limits<std::uint64_t>::max() >> shift))) throw bad();
  v <<= shift;
  if (v < (std::uint64_t(1) << 20)) throw Error(ErrorCode::invalid_argument, "a memory limit below 1 MiB cannot run anything: '" + text + "'");
  return v;
}

std::string format_bytes(std::uint64_t b) {
  static const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;  // the largest unit not above b
  while (u < 4 && b >= (std::uint64_t(1) << (10 * (u + 1)))) ++u;
  const std::uint64_t one = std::uint64_t(1) << (10 * u);
  if (b % one == 0) return std::to_string(b / one) + " " + unit[u];
  char buf[64];  // not a whole number of units: the bytes, and a rounded figure beside
  std::snprintf(buf, sizeof buf, " B (%.1f %s)", double(b) / double(one), unit[u]);
  return std::to_string(b) + buf;
}

std::int64_t live_bytes() { return process_live(t_state); }
std::int64_t peak_bytes() {
  const std::int64_t live = live_bytes(), pk = g_peak.load();
  return live > pk ? live : pk;
}
void reset_peak_bytes() { g_peak.store(live_bytes()); }
std::int64_t thread_net_bytes() { return t_state.net; }
bool limit_hit() { return g_hit.load(); }

BudgetScope::BudgetScope(const Budget& b) {
  ThreadState& t = t_state;
  saved_end_ = t.budget_end, saved_deadline_ns_ = t.deadline_ns;
  saved_bytes_ = static_cast<std::int64_t>(t.budget_bytes), saved_seconds_ = t.budget_seconds;
  if (b.bytes != 0 && b.bytes < std::uint64_t(kNone) && t.net + std::int64_t(b.bytes) < t.budget_end) {
    t.budget_end = t.net + static_cast<std::int64_t>(b.bytes);
    t.budget_bytes = b.bytes;
  }
  if (b.seconds > 0 && b.seconds <= 1e9) {
    const std::int64_t d = now_ns() + static_cast<std::int64_t>(std::ceil(b.seconds * 1e9));
    if (t.deadline_ns == 0 || d < t.deadline_ns) t.deadline_ns = d, t.budget_seconds = b.seconds;
  }
  t.expired = false;
  t.tick = 0;
  t.deferred = no_reason;
}

BudgetScope::~BudgetScope() {
  ThreadState& t = t_state;
  t.budget_end = saved_end_, t.deadline_ns = saved_deadline_ns_;
  t.budget_bytes = static_cast<std::uint64_t>(saved_bytes_), t.budget_seconds = saved_seconds_;
  t.expired = false;
  t.deferred = no_reason;
}

static LimitExceeded make_error(ThreadState& t, Reason r, std::uint64_t bytes, double seconds) {
  t.exempt = true;  // the message itself allocates
  std::string m = r == input_memory   ? "input memory limit of " + format_bytes(bytes) + " reached"
                  : r == input_time   ? "input time limit of " + seconds_text(seconds) + " s reached"
                  : r == process_memory ? "memory limit of " + format_bytes(g_limit.load()) + " reached"
                                        : std::string("out of memory");
  LimitExceeded e(m);
  t.exempt = false;
  return e;
}

LimitExceeded to_error(const std::bad_alloc&) {
  ThreadState& t = t_state;
  const Reason r = static_cast<Reason>(t.refused);  // no_reason: a real out-of-memory
  t.refused = no_reason;
  return make_error(t, r, t.refused_bytes, t.refused_seconds);
}

NoRefusalScope::NoRefusalScope() { ++t_state.no_refusal; }
NoRefusalScope::~NoRefusalScope() { --t_state.no_refusal; }

void checkpoint() {
  ThreadState& t = t_state;
  if (t.deadline_ns != 0 && !t.expired) t.tick = 0;  // read the clock now
  const Reason r = over(t, 0);
  if (t.no_refusal > 0) {  // called back from inside a NoRefusalScope: record only
    if (r != no_reason) defer(t, r, 0);
    return;
  }
  if (t.deferred != no_reason) {
    const Reason d = static_cast<Reason>(t.deferred);
    t.deferred = no_reason;
    throw make_error(t, d, t.refused_bytes, t.refused_seconds);
  }
  if (r == no_reason) return;
  g_hit.store(true, std::memory_order_relaxed);
  throw make_error(t, r, t.budget_bytes, t.budget_seconds);
}

void set_limit_exit_handler(LimitExitHandler h) {
  g_handler.store(h);
  static bool installed = false;
  if (!installed) {
    installed = true;
    g_previous_terminate = std::set_terminate(on_terminate);
  }
}

}  // namespace packoracle::limits

// ---- the replaced global allocation functions ([new.delete], all of them) ----------------------
namespace plim = packoracle::limits;

void* operator new(std::size_t n) { return plim::counted_new(n, 0, false); }
void* operator new[](std::size_t n) { return plim::counted_new(n, 0, false); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return plim::counted_new(n, 0, true); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return plim::counted_new(n, 0, true); }
void* operator new(std::size_t n, std::align_val_t a) { return plim::counted_new(n, std::size_t(a), false); }
void* operator new[](std::size_t n, std::align_val_t a) { return plim::counted_new(n, std::size_t(a), false); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return plim::counted_new(n, std::size_t(a), true); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return plim::counted_new(n, std::size_t(a), true); }
void operator delete(void* p) noexcept { plim::counted_delete(p); }
void operator delete[](void* p) noexcept { plim::counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { plim::counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { plim::counted_delete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { plim::counted_delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { plim::counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { plim::counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { plim::counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { plim::counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { plim::counted_delete(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { plim::counted_delete(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { plim::counted_delete(p); }
