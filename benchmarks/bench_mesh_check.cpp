// bench_mesh_check (issue #4 part A; issue #12 "mesh-check within 2× Epick, coplanar-neighbour
// meshes included"): the exact self-intersection pass (self_intersecting_pairs) and the whole
// check_mesh against the floating-point peer in the same run: CGAL PMP::self_intersections on
// Surface_mesh<Epick> with coordinates rounded to double. Rows: the 16 ETH stones and the 60 EPFL
// stones (totals), and one ETH stone (0884, 1088 faces) midpoint-subdivided 2 and 3 times (each
// triangle split into 4 coplanar ones: 17408 / 69632 faces, most neighbours coplanar).
// Each figure is the minimum over --repeat runs (default 3; the machine is shared).
// Usage: bench_mesh_check [DATA_ROOT] [--repeat N] [--per-stone]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <vector>

#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "src/geom3d/selfx_filter.hpp"

using namespace packoracle;
using Clock = std::chrono::steady_clock;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<Epick::Point_3>;

namespace {
int g_repeat = 3;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

template <class F>
double best_ms(F&& f) {
  double best = 1e300;
  for (int i = 0; i < g_repeat; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, ms(t0, Clock::now()));
  }
  return best;
}

// Each triangle → 4 (corners + edge midpoints, exact); shared edges share their midpoint.
Mesh subdivide(const Mesh& m) {
  Mesh out;
  out.vertices = m.vertices;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const Point3 &p = m.vertices[a], &q = m.vertices[b];
    out.vertices.push_back({(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2});
    const auto id = static_cast<std::uint32_t>(out.vertices.size() - 1);
    mid.emplace(key, id);
    return id;
  };
  for (const auto& t : m.faces) {
    const std::uint32_t a = t[0], b = t[1], c = t[2];
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.faces.push_back({a, ab, ca});
    out.faces.push_back({ab, b, bc});
    out.faces.push_back({ca, bc, c});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

struct Row {
  std::size_t faces = 0, pairs_exact = 0, pairs_epick = 0, bad = 0;
  long candidates = 0, fallback = 0;  // box pairs, pairs left to Epeck by the filter
  double read = 0, check = 0, sx = 0, epick = 0;
  void add(const Row& r) {
    candidates += r.candidates, fallback += r.fallback;
    faces += r.faces, pairs_exact += r.pairs_exact, pairs_epick += r.pairs_epick, bad += r.bad;
    read += r.read, check += r.check, sx += r.sx, epick += r.epick;
  }
};

Row measure(const Mesh& m, double read_ms) {
  Row r;
  r.faces = m.faces.size();
  r.read = read_ms;
  MeshReport rep;
  r.check = best_ms([&] { rep = check_mesh(m); });
  std::vector<std::pair<long, long>> pairs;
  r.sx = best_ms([&] { pairs = self_intersecting_pairs(m); });
  r.candidates = selfx::g_stats.candidates, r.fallback = selfx::g_stats.exact;
  SM sm;
  std::vector<SM::Vertex_index> vs;
  for (const auto& p : m.vertices)
    vs.push_back(sm.add_vertex(Epick::Point_3(to_double(p.x), to_double(p.y), to_double(p.z))));
  for (const auto& t : m.faces) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  std::vector<std::pair<SM::Face_index, SM::Face_index>> out;
  r.epick = best_ms([&] {
    out.clear();
    CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(out));
  });
  r.pairs_exact = pairs.size();
  r.pairs_epick = out.size();
  r.bad = (rep.valid && out.empty() && pairs.empty()) ? 0 : 1;
  return r;
}

void print_header() {
  std::printf("%-16s %7s %9s %10s %10s %10s %7s %9s %8s %6s %7s\n", "row", "F", "read_ms", "check_ms", "selfx_ms",
              "epick_ms", "ratio", "box_pairs", "to_exact", "pairs", "invalid");
}
void print(const char* name, const Row& r) {
  std::printf("%-16s %7zu %9.2f %10.2f %10.2f %10.2f %7.2f %9ld %8ld %6zu %7zu\n", name, r.faces, r.read, r.check,
              r.sx, r.epick, r.sx / r.epick, r.candidates, r.fallback, r.pairs_exact, r.bad);
  std::fflush(stdout);
}

Row run_dir(const std::string& dir, bool per_stone) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".obj") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  Row total;
  for (const auto& f : files) {
    const auto t0 = Clock::now();
    const Mesh m = read_mesh(f);
    const Row r = measure(m, ms(t0, Clock::now()));
    if (per_stone) print(std::filesystem::path(f).filename().c_str(), r);
    total.add(r);
  }
  return total;
}
}  // namespace

int main(int argc, char** argv) {
  std::string root = PACKORACLE_DATA_DEFAULT;
  bool per_stone = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) g_repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--per-stone")) per_stone = true;
    else root = argv[i];
  }
  print_header();
  print("eth16 (total)", run_dir(root + "/eth1100_subset", per_stone));
  print("epfl60 (total)", run_dir(root + "/stones3d/epfl_stonepacking3d_ex19", per_stone));
  const auto t0 = Clock::now();
  const Mesh base = read_mesh(root + "/eth1100_subset/0884.obj");
  const double read0 = ms(t0, Clock::now());
  Mesh m = subdivide(subdivide(base));
  print("0884 sub2 (17k)", measure(m, read0));
  m = subdivide(m);
  print("0884 sub3 (70k)", measure(m, read0));
  return 0;
}
