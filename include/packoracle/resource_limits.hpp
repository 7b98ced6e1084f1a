// packoracle/resource_limits.hpp — memory and time limits that give an answer (issue #13,
// docs/robustness.md "Resource limits"). Number model: none (byte counts and seconds).
//
// Memory is COUNTED, not guessed: packoracle_core replaces the global operator new/delete and
// installs GMP memory functions (mp_set_memory_functions; MPFR uses them too). Every counted
// allocation adds its malloc_usable_size to a per-thread counter (flushed to the process total in
// 1 MiB steps). Two limits are checked:
//  - the process limit (set_memory_limit; the CLI's --memory-limit, default default_memory_limit()),
//  - a per-input budget of the current thread (BudgetScope: bytes and seconds; certify --batch).
// Past a limit, operator new throws AllocationRefused (a std::bad_alloc: C++ code unwinds and frees
// what it built), GMP allocations are allowed but flag the overrun (GMP documents that a throw from
// its allocation functions has undefined results), and the next checkpoint() throws LimitExceeded.
// Backstops, both ending the process with the registered undecided document and exit 4 (never an
// abort or an OOM kill): a GMP allocation past 9/8 of the process limit, and std::terminate after a
// limit was hit (e.g. AllocationRefused inside a noexcept function).
#pragma once
#include <cstdint>
#include <new>
#include <string>

#include "packoracle/error.hpp"

namespace packoracle::limits {

// ---- process-wide memory limit ---------------------------------------------------------------
void set_memory_limit(std::uint64_t bytes);  // 0 = no limit
std::uint64_t memory_limit();
// Half of the machine's memory: min(physical RAM, cgroup memory.max) / 2, at least 256 MiB.
std::uint64_t default_memory_limit();
std::uint64_t physical_memory();
// BYTES: an integer with an optional binary suffix K, M, G, T (also KB/KiB ...): "300M" = 300 MiB;
// "none" = 0 (no limit). Anything else (or < 1 MiB) throws Error(invalid_argument).
std::uint64_t parse_bytes(const std::string& text);
std::string format_bytes(std::uint64_t bytes);  // "300 MiB", "1.5 GiB", "4096 B"

// Counted bytes in use by the process (within 1 MiB per thread) and the high-water mark.
std::int64_t live_bytes();
std::int64_t peak_bytes();
void reset_peak_bytes();
// Exact counted bytes allocated minus freed by the calling thread since it started.
std::int64_t thread_net_bytes();
// True once any limit (process memory, input memory or input time) has been exceeded.
bool limit_hit();

// ---- per-input budget (per thread) -----------------------------------------------------------
struct Budget {
  double seconds = 0;        // wall time for this input; 0 = none
  std::uint64_t bytes = 0;   // counted bytes this thread may hold beyond what it held at the start
};
// Installs `b` for the calling thread until destruction (nesting restores the outer budget).
// Only allocations and checkpoints of this thread are charged: threads a kernel starts itself
// (certify3d --jobs) are bounded by the process limit only.
class BudgetScope {
 public:
  explicit BudgetScope(const Budget& b);
  ~BudgetScope();
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

 private:
  std::int64_t saved_end_;
  std::int64_t saved_deadline_ns_;
  std::int64_t saved_bytes_;
  double saved_seconds_;
};

// Thrown by checkpoint(): a typed resource_limit error (exit 4, "undecided").
class LimitExceeded : public Error {
 public:
  explicit LimitExceeded(const std::string& message) : Error(ErrorCode::resource_limit, message) {}
};
// Thrown by operator new past a limit (a std::bad_alloc, so C++ code can unwind).
class AllocationRefused : public std::bad_alloc {
 public:
  const char* what() const noexcept override { return "allocation refused: resource limit reached"; }
};
// The typed error for a caught std::bad_alloc: names the limit that refused it, or "out of memory".
LimitExceeded to_error(const std::bad_alloc& e);

// Code that is not exception-safe runs inside a NoRefusalScope: every entry of the *_cgal.cpp files
// (an AllocationRefused thrown mid-construction of a General_polygon_set_2 left an object whose
// destructor crashed: certify --batch --input-memory-limit 2M, sparrow swim; docs/robustness.md).
// Inside, an allocation past the input budget, the input deadline or the process limit is granted
// and the overrun recorded (past 9/8 of the process limit the run ends with its document, as in GMP);
// the next checkpoint() outside every such scope throws LimitExceeded for it. Nests.
class NoRefusalScope {
 public:
  NoRefusalScope();
  ~NoRefusalScope();
  NoRefusalScope(const NoRefusalScope&) = delete;
  NoRefusalScope& operator=(const NoRefusalScope&) = delete;
};

// Cheap cooperative check, called in the kernels' main loops: throws LimitExceeded when the thread's
// input budget (time or bytes) or the process memory limit is exceeded, or when an overrun was
// recorded inside a NoRefusalScope (and none is open now). A few ns when nothing is.
void checkpoint();

// ---- last resort -----------------------------------------------------------------------------
// Called (with a short reason) when the process must end past a limit; must not return. The CLI
// prints its one undecided document (claim_output) and _Exit(4)s. Default: message on stderr, _Exit(4).
using LimitExitHandler = void (*)(const char* reason);
void set_limit_exit_handler(LimitExitHandler h);

}  // namespace packoracle::limits
