// bench_certify3d_scaling — issue #12 "sliding contacts and identical copies no worse than F log F in
// faces": certify3d on two-stone scenes against CGAL's Epick do_intersect on the same pair, one row per
// scene, each row in a forked child (its peak RSS is the row's own).
//   wall F : two boxes meshed with F = 12·n² faces each (tests/geom3d/grid_box.hpp): A = [0,1]³ on
//            the floor, B = [1,2]×[0,1]×[1/2,3/2] in face contact with A's side wall (touching), which
//            falls 1/2 to the floor sliding along the wall;
//   same   : two copies of a real stone at the same pose (identity);
//   moved  : the same after one exact rigid motion of both (quaternion [3,1,2,1], translation
//            (1/3, 1/7, 2/5)).
// Usage: bench_certify3d_scaling [--data DIR] [--max-n N]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Surface_mesh.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d.hpp"
#include "benchmarks/epick_mesh.hpp"
#include "tests/geom3d/grid_box.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secs(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

using bench::EK;
using bench::ESM;
using bench::to_epick;

Pose pose_of(const Matrix3& r, const Point3& t) {
  Pose p;
  p.rotation = r, p.translation = t;
  assess_rigidity(p);
  return p;
}

// Two stones (mesh indices ia, ib into meshes) in a box container.
Scene two_stone_scene(const Box3& box, const std::vector<Mesh>& meshes, std::size_t ia, const Pose& pa, std::size_t ib,
                      const Pose& pb) {
  Scene s;
  s.box = box;
  s.meshes = meshes;
  for (std::size_t k = 0; k < meshes.size(); ++k) s.mesh_paths.push_back("m" + std::to_string(k));
  for (auto [idx, pose, id] : {std::make_tuple(ia, pa, "a"), std::make_tuple(ib, pb, "b")}) {
    SceneStone st;
    st.id = id;
    st.mesh_path = st.mesh_text = s.mesh_paths[idx];
    st.mesh_index = idx;
    st.pose = pose;
    st.placed = posed(meshes[idx], pose);
    s.stones.push_back(st);
  }
  return s;
}

void row(const std::string& name, const Scene& scene) {
  const Mesh &a = scene.stones[0].placed, &b = scene.stones[1].placed;
  auto t0 = Clock::now();
  const Certify3dReport r = certify3d(scene, {1});
  auto t1 = Clock::now();
  for (const Mesh& m : scene.meshes) (void)check_mesh(m);
  auto t2 = Clock::now();
  const PairRelation rel = pair_relation(a, b);
  auto t3 = Clock::now();
  const auto drop = drop_against(b, a);  // b falls onto / along a (no floor)
  auto t4 = Clock::now();
  const ESM ea = to_epick(a), eb = to_epick(b);
  auto p0 = Clock::now();
  const bool hit = CGAL::Polygon_mesh_processing::do_intersect(ea, eb, CGAL::parameters::do_overlap_test_of_bounded_sides(true),
                                                             CGAL::parameters::do_overlap_test_of_bounded_sides(true));
  auto p1 = Clock::now();
  const PairResult& pr = r.pairs.at(0);
  std::cout << std::fixed << std::setprecision(3) << "| " << name << " | " << a.faces.size() << " | " << to_string(pr.relation)
            << " (" << to_string(rel) << ") | " << to_string(pr.intersection_volume) << " | "
            << (r.stones[1].drop_distance ? to_string(*r.stones[1].drop_distance) : std::string("null")) << " "
            << to_string(r.stones[1].drop_event) << " | " << secs(t0, t1) << " (mesh-check " << secs(t1, t2) << ") | "
            << secs(t2, t3) << " | " << secs(t3, t4) << " (" << (drop ? to_string(drop->t) : std::string("none")) << ") | "
            << secs(p0, p1) << " (" << (hit ? "hit" : "no hit") << ") | ";
  std::cout.flush();
}

void forked(const std::string& name, const std::function<Scene()>& make) {
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    row(name, make());
    std::exit(0);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) std::cout << ru.ru_maxrss / 1024 << " |\n";
  else std::cout << "FAILED (" << status << ") |\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  int max_n = 32;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--max-n") && i + 1 < argc) max_n = std::stoi(argv[++i]);
    else {
      std::cerr << "usage: bench_certify3d_scaling [--data DIR] [--max-n N]\n";
      return 2;
    }
  }
  std::cout << "| scene | faces per stone | relation (pair_relation) | intersection volume | drop of b | certify3d s "
               "| pair_relation s | drop_against(b, a) s | Epick do_intersect s | peak RSS MB |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  const Matrix3 id = quaternion_to_matrix(1, 0, 0, 0);
  for (int n = 4; n <= max_n; n *= 2)
    forked("wall " + std::to_string(12 * n * n), [&] {
      const std::vector<Mesh> m = {test::grid_box_mesh({0, 0, 0}, {1, 1, 1}, n)};
      const Box3 box{{0, 0, 0}, {2, 1, 2}};
      return two_stone_scene(box, m, 0, pose_of(id, {0, 0, 0}), 0, pose_of(id, {1, 0, ratio(1, 2)}));
    });
  for (const char* stone : {"0000.obj", "0068.obj"}) {
    const fs::path p = fs::path(data) / "eth1100_subset" / stone;
    if (!fs::exists(p)) {
      std::cout << "| " << stone << ": data not found, skipped |\n";
      continue;
    }
    for (bool moved : {false, true})
      forked(std::string(moved ? "moved " : "same ") + stone, [&] {
        const std::vector<Mesh> m = {read_mesh(p.string())};
        const Pose pose = moved ? pose_of(quaternion_to_matrix(3, 1, 2, 1), {ratio(1, 3), ratio(1, 7), ratio(2, 5)})
                                : pose_of(id, {0, 0, 0});
        const Box3 bb = bounding_box(posed(m[0], pose));
        const Box3 box{{bb.min.x - 1, bb.min.y - 1, bb.min.z}, {bb.max.x + 1, bb.max.y + 1, bb.max.z + 1}};
        return two_stone_scene(box, m, 0, pose, 0, pose);
      });
  }
  return 0;
}
