// bench_pack3d_voxel — time and honest density of the exact voxel DBL packer with void-fill
// (issue #11 §2.2–2.4) on the real stone sets. Scenes (built here, deterministic):
//   eth16  : the 16 ETH stones (../shared/data/eth1100_subset), box floor W × W m (default 3);
//   eth30 / eth60 : 30 / 60 stones, the 16 ETH meshes repeated in file order (copies share a mesh);
//   epfl60 : the 60 EPFL ex19 stones (../shared/data/stones3d/epfl_stonepacking3d_ex19), floor W × W cm
//            (default 40).
// Container height 100 (ETH, m) / 400 (EPFL, cm): never reached. Prints phases, ρ_honest, ρ_bbox, the
// certify3d verdict and the relaxation rounds; then, in the same run on the same scene, the fast peer
// (issue #11 §Benchmarks): the sampled heightmap packer (`pack3d heightmap --sampled`, pitch = the
// voxel size, same orientations) judged by certify3d, with its time, ρ and overlap count.
//
// Usage: bench_pack3d_voxel --set eth16|eth30|eth60|epfl60 --voxel V [--floor W] [--orientations identity|z|all]
//                           [--occupancy closed|open] [--no-settle] [--data DIR]
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "benchmarks/stack_scene.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_heightmap.hpp"
#include "packoracle/pack3d_voxel.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT, set = "eth16", voxel = "0.05", floor_w, orient = "z", occ = "closed";
  bool settle = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--data") data = next();
    else if (a == "--set") set = next();
    else if (a == "--voxel") voxel = next();
    else if (a == "--floor") floor_w = next();
    else if (a == "--orientations") orient = next();
    else if (a == "--occupancy") occ = next();
    else if (a == "--no-settle") settle = false;
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  const bool epfl = set == "epfl60";
  const fs::path dir = fs::path(data) / (epfl ? "stones3d/epfl_stonepacking3d_ex19" : "eth1100_subset");
  const std::vector<std::string> files = bench::objs(dir, SIZE_MAX);
  if (files.empty()) {
    std::cerr << "no stones in " << dir << "\n";
    return 77;
  }
  const std::size_t count = set == "eth30" ? 30 : set == "eth60" ? 60 : epfl ? 60 : 16;
  if (floor_w.empty()) floor_w = epfl ? "40" : "3";
  const Rational w = parse_exact(floor_w);

  const auto t0 = Clock::now();
  Scene scene;
  scene.box = {{0, 0, 0}, {w, w, Rational(epfl ? 400 : 100)}};
  for (std::size_t i = 0; i < std::min(count, files.size()); ++i) {
    scene.mesh_paths.push_back(files[i]);
    scene.meshes.push_back(read_mesh(files[i]));
  }
  for (std::size_t i = 0; i < count; ++i) {
    SceneStone st;
    st.mesh_index = i % scene.meshes.size();
    st.id = fs::path(files[st.mesh_index]).stem().string() + (count > files.size() ? "_" + std::to_string(i) : "");
    st.mesh_path = st.mesh_text = files[st.mesh_index];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) st.pose.rotation[r][c] = r == c ? 1 : 0;
    st.pose.translation = {0, 0, 0};
    st.placed = scene.meshes[st.mesh_index];
    scene.stones.push_back(std::move(st));
  }
  const auto t1 = Clock::now();
  VoxelPackOptions o;
  o.voxel = parse_exact(voxel);
  o.turns = orient == "identity" ? AxisTurns::identity : orient == "all" ? AxisTurns::all : AxisTurns::z;
  o.occupancy = occ == "open" ? VoxelOccupancy::open : VoxelOccupancy::closed;
  o.settle = settle;
  const VoxelPackResult r = pack3d_voxel(scene, o);
  const auto t2 = Clock::now();
  const double load = std::chrono::duration<double>(t1 - t0).count(), pack = std::chrono::duration<double>(t2 - t1).count();
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "set " << set << " stones " << count << " voxel " << voxel << " floor " << floor_w << " orientations " << orient
            << " occupancy " << occ << (settle ? " settle" : " no-settle") << "\n";
  std::cout << "grid " << r.grid[0] << "x" << r.grid[1] << "x" << r.grid[2] << " placed " << r.placed_count() << "/" << count
            << " relaxation rounds " << r.relaxation.rounds << " fixpoint " << r.relaxation.fixpoint << " moved/round";
  for (auto m : r.relaxation.moved_per_round) std::cout << " " << m;
  std::cout << "\n";
  if (r.settle) std::cout << "settle rounds " << r.settle->rounds << " fixpoint " << r.settle->fixpoint << "\n";
  const Metrics& m = r.certify.metrics;
  std::cout << "certify3d feasible " << r.certify.feasible << " pairs " << r.certify.counts.pairs_checked << " touching "
            << r.certify.counts.touching_pairs << "\n";
  std::cout << "used_height " << to_double(m.used_height) << " rho_honest " << (m.rho_honest ? to_double(*m.rho_honest) : 0.0)
            << " rho_bbox " << (m.rho_bbox ? to_double(*m.rho_bbox) : 0.0) << "\n";
  std::cout << "time load " << load << " s, pack+relax+settle+certify " << pack << " s\n";

  HeightmapPackOptions ho;  // the fast peer, same scene, same run
  ho.pitch = o.voxel;
  ho.turns = o.turns;
  ho.profile = ProfileModel::sampled;
  const auto t3 = Clock::now();
  const HeightmapPackResult hr = pack3d_heightmap(scene, ho);
  const auto t4 = Clock::now();
  Certify3dOptions co;
  co.jobs = 2;
  const Certify3dReport hc = certify3d(hr.scene, co);
  const auto t5 = Clock::now();
  const Metrics& hm = hc.metrics;
  std::cout << "peer sampled heightmap (pitch " << voxel << "): placed " << hr.placed.size() << "/" << count << " certify3d "
            << (hc.feasible ? "feasible" : "infeasible") << " overlapping pairs " << hc.counts.overlapping_pairs << " rho_honest "
            << (hm.rho_honest ? to_double(*hm.rho_honest) : 0.0) << " rho_bbox " << (hm.rho_bbox ? to_double(*hm.rho_bbox) : 0.0)
            << " time pack " << std::chrono::duration<double>(t4 - t3).count() << " s + certify "
            << std::chrono::duration<double>(t5 - t4).count() << " s; voxel / peer pack time "
            << pack / std::chrono::duration<double>(t4 - t3).count() << "\n";
  return 0;
}
