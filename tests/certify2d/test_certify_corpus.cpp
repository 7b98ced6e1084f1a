// Corpus tests for `certify` (issue #3): every sparrow solution in esicup/solutions compared with
// the independent exact re-verification solutions/exact_check.csv (decimal and binary32
// readings), and the Frahan claimed layouts cross-checked against a Boolean-only pair count.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;

namespace {

struct Row {
  std::string file;
  long overlapping = 0, container = 0, touching = 0, f32_overlapping = 0, f32_touching = 0;
  bool demand_ok = true, rot_ok = true;
};

std::vector<Row> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) head.push_back(c);
  }
  auto col = [&](const char* name) {
    for (size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return k;
    FAIL("exact_check.csv has no column " << name);
    return size_t(0);
  };
  const size_t cf = col("file"), co = col("overlapping_pairs"), cc = col("container_violations"),
               ct = col("touching_pairs_no_overlap"), cfo = col("f32_overlapping_pairs"), cft = col("f32_touching_pairs"),
               cd = col("demand_ok"), cr = col("rotations_allowed");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) f.push_back(c);
    Row r;
    r.file = f[cf];
    r.overlapping = std::stol(f[co]);
    r.container = std::stol(f[cc]);
    r.touching = std::stol(f[ct]);
    r.f32_overlapping = std::stol(f[cfo]);
    r.f32_touching = std::stol(f[cft]);
    r.demand_ok = f[cd] == "True";
    r.rot_ok = f[cr] == "True";
    rows.push_back(r);
  }
  return rows;
}

struct Outcome {
  std::string verdict;
  long overlapping = -1, container = -1, touching = -1;
  std::string error;
};

void run_corpus(NumberModel model) {
  const std::string root = test::data_root() + "/esicup/solutions";
  if (!std::filesystem::exists(root + "/exact_check.csv")) {
    PACKORACLE_SKIP(root << "/exact_check.csv not found (set PACKORACLE_DATA)");
  }
  const std::vector<Row> rows = read_csv(root + "/exact_check.csv");
  REQUIRE(rows.size() == 726);
  std::vector<Outcome> out(rows.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t k; (k = next++) < rows.size();) {
      std::string f = rows[k].file;
      f = f.substr(0, f.size() - 4) + ".solution.json";  // .svg → .solution.json
      try {
        ReadRequest rq;
        rq.layout_path = root + "/" + f;
        rq.numbers = model;
        auto L = read_layouts(rq);
        Options o;
        o.numbers = model;
        Report r = certify::certify(L.at(0), o);
        out[k] = {to_string(r.verdict), r.overlapping_pairs, r.container_violations, r.touching_pairs, ""};
      } catch (const std::exception& e) {
        out[k].error = e.what();
      }
    }
  };
  const unsigned nt = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < nt; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  long infeasible = 0, touching_files = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const Outcome& o = out[k];
    INFO(r.file << " (" << to_string(model) << ")");
    REQUIRE(o.error == "");
    const long ov = model == NumberModel::binary32 ? r.f32_overlapping : r.overlapping;
    const long tp = model == NumberModel::binary32 ? r.f32_touching : r.touching;
    const bool feasible = ov == 0 && r.container == 0 && r.demand_ok && r.rot_ok;
    CHECK(o.overlapping == ov);
    CHECK(o.container == r.container);
    CHECK(o.touching == tp);
    CHECK(o.verdict == (feasible ? "feasible" : "infeasible"));
    infeasible += o.verdict == "infeasible";
    touching_files += o.touching > 0;
  }
  // README §6: 9 overlapping files exactly, 8 under f32
  CHECK(infeasible == (model == NumberModel::binary32 ? 8 : 9));
  (void)touching_files;
}

}  // namespace

TEST_CASE("corpus: every sparrow solution matches exact_check.csv (decimal)", "[corpus]") { run_corpus(NumberModel::decimal); }
TEST_CASE("corpus: every sparrow solution matches the f32_* columns (binary32)", "[corpus]") { run_corpus(NumberModel::binary32); }

TEST_CASE("corpus: Frahan claimed layouts, pair counts cross-checked with Booleans", "[corpus]") {
  const std::string root = test::data_root() + "/frahan2d";
  if (!std::filesystem::exists(root)) {
    PACKORACLE_SKIP(root << " not found (set PACKORACLE_DATA)");
  }
  long layouts = 0;
  for (const char* name : {"pack2dstudy_boundary_Lhole40.json", "pack2dstudy_hard_3holes90.json", "pack2dstudy_oversub60.json",
                           "pack2dstudy_saturated24.json", "packbench_oversub_Lhole60.json"}) {
    ReadRequest rq;
    rq.layout_path = root + "/" + name;
    for (const Layout& L : read_layouts(rq)) {
      INFO(name << " / " << L.name);
      ++layouts;
      Report r = certify::certify(L, Options{});
      // independent method: exact intersection area > 0 for every pair (CGAL Booleans, no predicates)
      long pairs = 0;
      Rational max_area = 0;
      const auto& P = r.figure.placed;
      for (size_t i = 0; i < P.size(); ++i)
        for (size_t j = i + 1; j < P.size(); ++j) {
          const Rational a = intersection_area(P[i], P[j]);
          if (a > 0) ++pairs;
          if (a > max_area) max_area = a;
        }
      CHECK(r.overlapping_pairs == pairs);
      CHECK(std::get<Rational>(r.metrics.max_overlap_area) == max_area);
      CHECK(r.verdict == (pairs > 0 || r.container_violations + r.hole_violations > 0 ? Verdict::infeasible : Verdict::feasible));
    }
  }
  CHECK(layouts == 14);
}
