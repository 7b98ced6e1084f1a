// bench_mesh_check (issue #4, part A): mesh-check per ETH stone, exact (packoracle: topology,
// exact volume/COM, exact self-intersection with Epeck and a box broad phase) against a
// floating-point peer in the same run: CGAL PMP::self_intersections on Surface_mesh<Epick>
// with coordinates rounded to double. One run each. Usage: bench_mesh_check [DATA_ROOT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"

using namespace packoracle;
using Clock = std::chrono::steady_clock;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<Epick::Point_3>;

static double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : PACKORACLE_DATA_DEFAULT;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(root + "/eth1100_subset"))
    if (e.path().extension() == ".obj") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::printf("%-10s %6s %12s %14s %14s %14s %8s\n", "stone", "F", "read_ms", "check_exact_ms", "selfx_exact_ms",
              "selfx_epick_ms", "pairs");
  double t_read = 0, t_check = 0, t_sx = 0, t_epick = 0;
  for (const auto& f : files) {
    const auto t0 = Clock::now();
    const Mesh m = read_mesh(f);
    const auto t1 = Clock::now();
    const MeshReport r = check_mesh(m);
    const auto t2 = Clock::now();
    const auto pairs = self_intersecting_pairs(m);
    const auto t3 = Clock::now();
    SM sm;
    std::vector<SM::Vertex_index> vs;
    for (const auto& p : m.vertices) vs.push_back(sm.add_vertex(Epick::Point_3(to_double(p.x), to_double(p.y), to_double(p.z))));
    for (const auto& t : m.faces) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
    std::vector<std::pair<SM::Face_index, SM::Face_index>> out;
    CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(out));
    const auto t4 = Clock::now();
    std::printf("%-10s %6zu %12.2f %14.2f %14.2f %14.2f %8zu%s\n", std::filesystem::path(f).filename().c_str(),
                m.faces.size(), ms(t0, t1), ms(t1, t2), ms(t2, t3), ms(t3, t4), pairs.size(),
                (r.valid && out.empty()) ? "" : "  (!)");
    t_read += ms(t0, t1), t_check += ms(t1, t2), t_sx += ms(t2, t3), t_epick += ms(t3, t4);
  }
  std::printf("%-10s %6s %12.2f %14.2f %14.2f %14.2f\n", "total", "", t_read, t_check, t_sx, t_epick);
  return 0;
}
