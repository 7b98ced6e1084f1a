// bench_certify3d — exact certify3d against a floating-point CGAL Epick do_intersect pass on the same
// scene, in one run (issue #4, "Speed"). Scenes (built here, deterministic):
//   eth16  : the 16 ETH stones (../shared/data/eth1100_subset) on a 4×4 grid at pitch 0.8 (m),
//            lifted by (i mod 3)/10 above the floor → neighbour overlaps, contacts and drops;
//   epfl60 : the 60 EPFL ex19 stones (../shared/data/stones3d/epfl_stonepacking3d_ex19) on an
//            8-column grid at pitch 12 (cm), lifted by (i mod 3) cm;
//   "stack": half the stones on a non-overlapping grid on the floor, the other half above them
//            (offset pitch/8, gap `lift` above the layer top): exact drop events, no bbox pairs.
// Peer: for every pair whose bounding boxes meet, CGAL::Polygon_mesh_processing::do_intersect on
// Surface_mesh<Epick::Point_3> (double coordinates) with do_overlap_test_of_bounded_sides(true) —
// what a fast packer would call "intersecting" (it cannot tell touching from overlapping).
//
// Usage: bench_certify3d [--data DIR] [--jobs N]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "benchmarks/epick_mesh.hpp"
#include "benchmarks/stack_scene.hpp"
#include "packoracle/certify3d.hpp"
#include "packoracle/certify3d_json.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/scene3d_json.hpp"
#include "packoracle/mesh_check.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secs(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// grid: stone i at column i mod cols, row i / cols (pitch), lifted by lift·(i mod 3).
// stack: benchmarks/stack_scene.hpp (half on a floor grid, half `lift` above the first layer).
std::string scene_json(const std::vector<std::string>& files, int cols, const Rational& pitch, const Rational& lift,
                       const Rational& wall, bool stack) {
  if (stack) return bench::stack_scene_json(files, cols, lift, wall);
  std::vector<Box3> boxes;
  for (const std::string& f : files) boxes.push_back(bounding_box(read_mesh(f)));
  const long rows = static_cast<long>((files.size() + cols - 1) / cols);
  std::string s = "{\"container\": {\"box\": {\"min\": [\"" + to_string(Rational(-wall)) + "\", \"" +
                  to_string(Rational(-wall)) + "\", 0], \"max\": [\"" + to_string(Rational(pitch * cols + wall)) + "\", \"" +
                  to_string(Rational(pitch * rows + wall)) + "\", \"" + to_string(Rational(wall * 4)) + "\"]}}, \"stones\": [";
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Box3& b = boxes[i];
    const Rational x = pitch * static_cast<long>(i % cols) - (b.min.x + b.max.x) / 2;
    const Rational y = pitch * static_cast<long>(i / cols) - (b.min.y + b.max.y) / 2;
    const Rational z = -b.min.z + Rational(lift * static_cast<long>(i % 3));
    s += std::string(i ? ", " : "") + "{\"id\": \"" + fs::path(files[i]).stem().string() + "\", \"mesh\": \"" + files[i] +
         "\", \"pose\": {\"translation\": [\"" + to_string(x) + "\", \"" + to_string(y) + "\", \"" + to_string(z) + "\"]}}";
  }
  return s + "]}";
}

using bench::EK;
using bench::ESM;
using bench::to_epick;

void run(const std::string& name, const std::vector<std::string>& files, int cols, const Rational& pitch,
         const Rational& lift, const Rational& wall, bool stack, unsigned jobs) {
  if (files.empty()) {
    std::cout << name << ": data not found, skipped\n";
    return;
  }
  const Json doc = parse_json_exact(scene_json(files, cols, pitch, lift, wall, stack), name);
  auto t0 = Clock::now();
  const Scene scene = read_scene_json(doc, "");
  auto t1 = Clock::now();
  const Certify3dReport r1 = certify3d(scene, {1});
  auto t2 = Clock::now();
  const Certify3dReport rj = certify3d(scene, {jobs});
  auto t3 = Clock::now();
  const bool identical = dump(to_json(r1, scene)) == dump(to_json(rj, scene));
  std::size_t overlap = 0, touching = 0, separate = 0;
  for (const PairResult& p : r1.pairs)
    overlap += p.relation == PairRelation::overlap, touching += p.relation == PairRelation::touching,
        separate += p.relation == PairRelation::separate;
  std::map<std::string, int> events;
  for (const StoneResult& s : r1.stones) ++events[to_string(s.drop_event)];
  std::string drops;
  for (const auto& [k, v] : events) drops += (drops.empty() ? "" : " ") + k + ":" + std::to_string(v);
  // Cross-check of every drop that ends on a stone with the corefinement classifier (independent
  // method): touching at t*, overlapping at t* + 10^-6.
  std::size_t drop_checked = 0, drop_ok = 0;
  for (std::size_t i = 0; i < r1.stones.size(); ++i) {
    const StoneResult& st = r1.stones[i];
    if (!st.drop_against || st.drop_event == DropEvent::overlap) continue;
    ++drop_checked;
    auto down = [&](const Rational& t) {
      Mesh m = scene.stones[i].placed;
      for (Point3& v : m.vertices) v.z -= t;
      return classify_pair(m, scene.stones[*st.drop_against].placed).relation;
    };
    const Rational eps(1, 1000000);
    drop_ok += down(*st.drop_distance) == PairRelation::touching && down(*st.drop_distance + eps) == PairRelation::overlap;
  }
  // Phase split (1 job): part A's mesh checks, then the exact pair classification alone.
  auto c0 = Clock::now();
  for (const Mesh& m : scene.meshes) (void)check_mesh(m);
  auto c1 = Clock::now();
  for (const PairResult& p : r1.pairs) (void)classify_pair(scene.stones[p.a].placed, scene.stones[p.b].placed);
  auto c2 = Clock::now();
  // Issue #12: the relations alone (proven float filter, exact fallback), then the exact volumes of
  // the overlapping pairs only.
  std::size_t rel_disagree = 0;
  for (const PairResult& p : r1.pairs)
    rel_disagree += pair_relation(scene.stones[p.a].placed, scene.stones[p.b].placed) != p.relation;
  auto c3 = Clock::now();
  for (const PairResult& p : r1.pairs)
    if (p.relation == PairRelation::overlap) (void)classify_pair(scene.stones[p.a].placed, scene.stones[p.b].placed);
  auto c4 = Clock::now();
  // Peer: floating-point do_intersect (with bounded-side test) on the same bbox-meeting pairs.
  auto p0 = Clock::now();
  std::vector<ESM> em;
  for (const SceneStone& s : scene.stones) em.push_back(to_epick(s.placed));
  std::size_t peer_hits = 0, disagree = 0;
  for (const PairResult& p : r1.pairs) {
    const bool hit = CGAL::Polygon_mesh_processing::do_intersect(
        em[p.a], em[p.b], CGAL::parameters::do_overlap_test_of_bounded_sides(true),
        CGAL::parameters::do_overlap_test_of_bounded_sides(true));
    peer_hits += hit;
    disagree += hit != (p.relation != PairRelation::separate);
  }
  auto p1 = Clock::now();
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "| " << name << " | " << scene.stones.size() << " | " << r1.pairs.size() << " | " << overlap << "/"
            << touching << "/" << separate << " | " << drops << " | " << secs(t0, t1) << " | " << secs(t1, t2) << " (mesh-check "
            << secs(c0, c1) << ", pairs " << secs(c1, c2) << ", relations " << secs(c2, c3) << ", overlap volumes " << secs(c3, c4) << ")"
            << " | " << secs(t2, t3) << " (" << jobs << ") | " << (identical ? "yes" : "NO") << " | " << secs(p0, p1)
            << " | " << peer_hits << " | " << disagree << " | " << drop_ok << "/" << drop_checked << " | " << (r1.feasible ? "feasible" : "infeasible") << " | "
            << to_double(*r1.metrics.rho_honest) << " / " << to_double(*r1.metrics.rho_bbox) << " | "
            << (secs(p0, p1) > 0 ? secs(c2, c3) / secs(p0, p1) : 0.0) << " | " << rel_disagree << " |\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  unsigned jobs = 2;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--jobs") && i + 1 < argc) jobs = static_cast<unsigned>(std::stoul(argv[++i]));
    else {
      std::cerr << "usage: bench_certify3d [--data DIR] [--jobs N]\n";
      return 2;
    }
  }
  std::cout << "| scene | stones | bbox pairs | overlap/touch/separate | drop events | read s | certify3d s (1 job) "
               "| certify3d s (jobs) | identical | Epick do_intersect s | Epick hits | disagree | drop cross-check | verdict | rho_honest / rho_bbox | relations / Epick | relation disagree |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto eth = bench::objs(fs::path(data) / "eth1100_subset", 16);
  const auto epfl = bench::objs(fs::path(data) / "stones3d/epfl_stonepacking3d_ex19", 60);
  run("eth16 grid", eth, 4, parse_exact("0.8"), parse_exact("0.1"), 2, false, jobs);
  run("eth16 stack", eth, 4, 0, parse_exact("0.05"), 4, true, jobs);
  run("epfl60 grid", epfl, 8, 12, 1, 30, false, jobs);
  run("epfl60 stack", epfl, 6, 0, parse_exact("0.5"), 60, true, jobs);
  return 0;
}
