// Soak and per-input limits of the batch path (issue #13, docs/robustness.md "Soak").
// The soak repeats the work of `certify --batch` per input (read_layouts, certify, to_json, as
// run_one and the batch writer do) over the whole sparrow corpus 10 times in this one process, on
// 2 threads like --jobs 2, and measures the counted live bytes (packoracle/resource_limits.hpp) and
// the RSS after each pass. Memory after pass 1 must stay flat: a leak of even one small object per
// input (726 inputs a pass) would add > 64 KiB a pass and fail the bound below.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"
#include "packoracle/input_limits.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/resource_limits.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
namespace L = packoracle::limits;

namespace {
long rss_kib() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  in >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}
std::vector<std::string> corpus_files(const std::string& root) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().string().size() > 14 &&
        e.path().string().compare(e.path().string().size() - 14, 14, ".solution.json") == 0)
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}
// One input as the batch does it: a JSON line, or the error line.
std::string certify_line(const std::string& path) {
  try {
    certify::ReadRequest rq;
    rq.layout_path = path;
    std::string text;
    for (certify::Layout& lay : certify::read_layouts(rq)) text += certify::to_json(certify::certify(lay, certify::Options{})).dump() + "\n";
    return text;
  } catch (const Error& e) {
    return std::string("error ") + e.what() + "\n";
  }
}
}  // namespace

TEST_CASE("soak: the batch path over the whole corpus, 10 passes in one process, memory stays flat", "[.soak][soak]") {
  const std::string root = test::data_root() + "/esicup/solutions";
  if (!std::filesystem::exists(root)) PACKORACLE_SKIP(root << " not found (set PACKORACLE_DATA)");
  const std::vector<std::string> files = corpus_files(root);
  REQUIRE(files.size() >= 726);
  const int passes = 10;
  std::vector<std::int64_t> live(passes);
  std::vector<long> rss(passes);
  std::vector<std::string> first(files.size());
  long mismatches = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int p = 0; p < passes; ++p) {
    std::vector<std::string> out(files.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t k; (k = next++) < files.size();) out[k] = certify_line(files[k]);
    };
    std::thread other(worker);
    worker();
    other.join();
    if (p == 0) first = out;
    else
      for (size_t k = 0; k < files.size(); ++k) mismatches += out[k] != first[k];
    out.clear();
    out.shrink_to_fit();
    live[p] = L::live_bytes();
    rss[p] = rss_kib();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("soak pass %d: %zu inputs, counted live %lld B, RSS %ld KiB, %.1f s\n", p + 1, files.size(),
                static_cast<long long>(live[p]), rss[p], s);
    std::fflush(stdout);
  }
  CHECK(mismatches == 0);  // the same bytes every pass
  const std::int64_t growth = live[passes - 1] - live[0];
  std::int64_t max_step = 0;
  for (int p = 1; p < passes; ++p) max_step = std::max(max_step, live[p] - live[0]);
  std::printf("soak: counted growth after pass 1: %lld B (max %lld B); RSS %ld -> %ld KiB; peak %lld B\n",
              static_cast<long long>(growth), static_cast<long long>(max_step), rss[0], rss[passes - 1],
              static_cast<long long>(L::peak_bytes()));
  CHECK(max_step < 64 * 1024 + 2 * (1 << 20));  // 2 threads' flush granularity (1 MiB each) + 64 KiB
  CHECK(rss[passes - 1] - rss[0] < 16 * 1024);  // RSS: allocator noise only (16 MiB)
}

TEST_CASE("per-input budget: a corpus layout over its memory budget is undecided, the next input is not", "[certify][limits]") {
  const std::string root = test::data_root() + "/esicup/solutions/sparrow_records";
  if (!std::filesystem::exists(root)) PACKORACLE_SKIP(root << " not found (set PACKORACLE_DATA)");
  certify::ReadRequest rq;
  rq.layout_path = root + "/final_best_swim.solution.json";
  std::exception_ptr ep;
  bool limited = false;
  {
    L::BudgetScope scope(L::Budget{0, 64 << 10});
    try {
      for (certify::Layout& lay : certify::read_layouts(rq)) certify::certify(lay, certify::Options{});
    } catch (const L::LimitExceeded&) {
      limited = true;
    } catch (const std::bad_alloc&) {
      limited = true;
      ep = std::current_exception();
    }
  }
  CHECK(limited);
  if (ep) {
    try {
      std::rethrow_exception(ep);
    } catch (const std::bad_alloc& e) {
      CHECK(L::to_error(e).message() == "input memory limit of 64 KiB reached");
    }
  }
  // the same input within a generous budget: certified (exact_check.csv: swim's record is feasible)
  L::BudgetScope scope(L::Budget{60, 1ull << 30});
  auto lays = certify::read_layouts(rq);
  CHECK(certify::certify(lays.at(0), certify::Options{}).verdict == certify::Verdict::feasible);
}

TEST_CASE("input limits: items per layout", "[certify][limits]") {
  L::InputLimits l;
  l.layout_items = 2;  // own_feasible.json has 3 placements
  L::set_input_limits(l);
  certify::ReadRequest rq;
  rq.layout_path = test::fixture("certify2d/own_feasible.json");
  ErrorCode code = ErrorCode::internal;
  try {
    certify::read_layouts(rq);
  } catch (const Error& e) {
    code = e.code();
  }
  l.layout_items = 3;
  L::set_input_limits(l);
  CHECK_NOTHROW(certify::read_layouts(rq));
  L::set_input_limits(L::InputLimits{});
  CHECK(code == ErrorCode::input_too_large);
}

// Regression (docs/robustness.md): an input budget refused an allocation inside CGAL's polygon-set
// union and the unwinding crashed in ~General_polygon_set_2 (SIGSEGV: certify --batch
// --input-memory-limit 2M on sparrow's swim solutions). Inside CGAL the overrun is now granted and
// recorded; the checkpoint after the call makes the input undecided. Oracle: n disjoint unit squares
// have union area n exactly; a crash fails the test process.
TEST_CASE("per-input budget: an overrun inside CGAL's union is undecided at the next checkpoint, never a crash", "[certify][limits]") {
  std::vector<Polygon> squares;
  const long n = 600;
  for (long i = 0; i < n; ++i) {
    const Rational x = 2 * i + Rational(1, 3), y = Rational(i % 7, 5);
    squares.push_back(Polygon{{{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}, {}});
  }
  int limited = 0, finished = 0;
  for (std::uint64_t budget = 16 << 10; budget <= (8u << 20); budget *= 2) {
    L::BudgetScope scope(L::Budget{0, budget});
    try {
      const Rational a = union_area(squares);
      L::checkpoint();
      CHECK(a == n);
      ++finished;
    } catch (const L::LimitExceeded& e) {
      CHECK(e.message() == "input memory limit of " + L::format_bytes(budget) + " reached");
      ++limited;
    }
  }
  CHECK(limited > 0);   // the small budgets are exceeded (inside CGAL: nothing else allocates here)
  CHECK(finished > 0);  // 8 MiB is enough
  CHECK(union_area(squares) == n);
}
