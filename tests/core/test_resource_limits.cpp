// Resource limits (issue #13, docs/robustness.md "Resource limits"): the byte counter, per-input
// budgets, the process limit, and the BYTES syntax. Oracles: the sizes the test itself requests
// (a counter that missed an allocation, or a limit that did not refuse, fails these).
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <chrono>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#include "packoracle/resource_limits.hpp"

using namespace packoracle;
namespace L = packoracle::limits;

TEST_CASE("BYTES syntax: binary suffixes, none, refusals", "[core][limits]") {
  CHECK(L::parse_bytes("300M") == 300ull << 20);
  CHECK(L::parse_bytes("300MiB") == 300ull << 20);
  CHECK(L::parse_bytes("2G") == 2ull << 30);
  CHECK(L::parse_bytes("1T") == 1ull << 40);
  CHECK(L::parse_bytes("2048K") == 2ull << 20);
  CHECK(L::parse_bytes("1048576") == 1ull << 20);
  CHECK(L::parse_bytes("none") == 0);
  for (const char* bad : {"", "M", "-1M", "1.5G", "1X", "300 M", "0", "512K", "99999999999999999999", "16777216T", " 1G"})
    CHECK_THROWS_AS(L::parse_bytes(bad), Error);
  CHECK(L::format_bytes(300ull << 20) == "300 MiB");
  CHECK(L::format_bytes(3ull << 30) == "3 GiB");
  CHECK(L::format_bytes((3ull << 30) + 1) == "3221225473 B (3.0 GiB)");
  CHECK(L::default_memory_limit() >= (256ull << 20));
  CHECK(L::default_memory_limit() <= L::physical_memory());
}

TEST_CASE("the counter sees C++ and GMP allocations of this thread", "[core][limits]") {
  const std::int64_t n0 = L::thread_net_bytes();
  {
    std::vector<char> v(10 << 20);
    const std::int64_t d = L::thread_net_bytes() - n0;
    CHECK(d >= (10 << 20));
    CHECK(d < (10 << 20) + (64 << 10));
    CHECK(L::peak_bytes() >= L::live_bytes());
  }
  CHECK(L::thread_net_bytes() - n0 < (64 << 10));
  {
    mpz_class x = 1;
    x <<= 1 << 24;  // 2^(2^24): 2 MiB of limbs, allocated by GMP
    const std::int64_t d = L::thread_net_bytes() - n0;
    CHECK(d >= (2 << 20));
    CHECK(d < (2 << 20) + (64 << 10));
  }
  CHECK(L::thread_net_bytes() - n0 < (64 << 10));
}

TEST_CASE("an input memory budget refuses C++ allocations past it, then lets go", "[core][limits]") {
  {
    L::BudgetScope scope(L::Budget{0, 1 << 20});
    std::vector<char> small(512 << 10);  // within the budget
    bool refused = false;
    try {
      std::vector<char> big(2 << 20);
    } catch (const L::AllocationRefused& e) {
      refused = true;
      CHECK(L::to_error(e).message() == "input memory limit of 1 MiB reached");
      CHECK(L::to_error(e).code() == ErrorCode::resource_limit);
    }
    CHECK(refused);
    L::checkpoint();  // the refused block was never charged: still within the budget
  }
  std::vector<char> after(4 << 20);  // the scope is gone
  CHECK(after.size() == (4u << 20));
}

// Past a budget every allocation of the thread is refused, Catch's own included: the checks below
// run after the scope ends, on values kept without allocating.
TEST_CASE("GMP past the input budget is not failed; the next checkpoint throws", "[core][limits]") {
  std::size_t bits = 0;
  bool threw = false, threw_after_free = false;
  std::exception_ptr ep;
  {
    L::BudgetScope scope(L::Budget{0, 1 << 20});
    mpz_class x = 3;
    x <<= 1 << 24;  // 2 MiB of limbs: over the budget inside GMP, which must not see a failure
    bits = mpz_sizeinbase(x.get_mpz_t(), 2);
    try {
      L::checkpoint();
    } catch (const L::LimitExceeded&) {
      threw = true;
      ep = std::current_exception();
    }
    mpz_class(0).swap(x);  // freed: within the budget again
    try {
      L::checkpoint();
    } catch (const L::LimitExceeded&) {
      threw_after_free = true;
    }
  }
  CHECK(bits == (1u << 24) + 2);
  REQUIRE(threw);
  CHECK_FALSE(threw_after_free);
  try {
    std::rethrow_exception(ep);
  } catch (const L::LimitExceeded& e) {
    CHECK(e.code() == ErrorCode::resource_limit);
    CHECK(e.message() == "input memory limit of 1 MiB reached");
  }
}

TEST_CASE("an input time budget: checkpoint throws once the deadline passed", "[core][limits]") {
  const auto t0 = std::chrono::steady_clock::now();
  long calls = 0;
  std::exception_ptr ep;
  bool refused_new = false;
  {
    L::BudgetScope scope(L::Budget{0.05, 0});
    try {
      for (;; ++calls) L::checkpoint();
    } catch (const L::LimitExceeded&) {
      ep = std::current_exception();
    }
    try {  // past the deadline operator new refuses too (allocation is a checkpoint CGAL cannot skip)
      std::vector<char> v(100);
    } catch (const L::AllocationRefused&) {
      refused_new = true;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(s >= 0.05);
  CHECK(s < 2.0);
  CHECK(calls > 0);
  CHECK(refused_new);
  REQUIRE(ep);
  try {
    std::rethrow_exception(ep);
  } catch (const L::LimitExceeded& e) {
    CHECK(e.message() == "input time limit of 0.05 s reached");
  }
}

TEST_CASE("budgets nest and are per thread", "[core][limits]") {
  L::BudgetScope outer(L::Budget{0, 1 << 20});
  {
    L::BudgetScope inner(L::Budget{0, 64 << 20});  // cannot widen the outer budget
    CHECK_THROWS_AS(std::vector<char>(2 << 20), std::bad_alloc);
  }
  bool other_ok = false;
  std::thread([&] {  // another thread has no budget
    std::vector<char> v(8 << 20);
    other_ok = v.size() == (8u << 20);
  }).join();
  CHECK(other_ok);
}

TEST_CASE("the process memory limit refuses past it and is lifted by 0", "[core][limits]") {
  const std::uint64_t saved = L::memory_limit();
  L::set_memory_limit(static_cast<std::uint64_t>(L::live_bytes()) + (16 << 20));
  bool refused = false;
  try {
    std::vector<char> v(64 << 20);
  } catch (const std::bad_alloc& e) {
    refused = true;
    CHECK(L::to_error(e).message().rfind("memory limit of ", 0) == 0);
  }
  L::set_memory_limit(0);
  CHECK(refused);
  std::vector<char> v(64 << 20);
  CHECK(v.size() == (64u << 20));
  L::set_memory_limit(saved);
}
