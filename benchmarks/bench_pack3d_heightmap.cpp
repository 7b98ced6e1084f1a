// bench_pack3d_heightmap — the exact heightmap packer (issue #11 §2.1) against its sampled peer
// (--sampled: the seed's vertex / centroid / cell-centre profiles) in the same run, on the same
// stones and options: pack time, certify3d verdict, ρ_honest, ρ_bbox, overlapping pairs and their
// exact volume. Stone sets (../shared/data):
//   eth16  : the 16 ETH stones (m), box floor F×F, pitch h;
//   epfl60 : the 60 EPFL ex19 stones (cm);
//   ethN   : N ETH-sized stones = the 16 ETH stones repeated (copy k of stone i is the same mesh).
// Usage: bench_pack3d_heightmap [--data DIR] [--set eth16|epfl60|eth30|eth60|all] [--orientations identity|z|all]
#include <chrono>
#include <ctime>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "benchmarks/stack_scene.hpp"
#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_heightmap.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// n stones cycling through `files`; box [0,F]×[0,F]×[0,Z]
Scene make_scene(const std::vector<std::string>& files, std::size_t n, const Rational& F, const Rational& Z) {
  Scene s;
  s.box = {{0, 0, 0}, {F, F, Z}};
  for (const std::string& f : files) {
    s.mesh_paths.push_back(f);
    s.meshes.push_back(read_mesh(f));
  }
  for (std::size_t k = 0; k < n; ++k) {
    SceneStone st;
    st.mesh_index = k % files.size();
    st.id = fs::path(files[st.mesh_index]).stem().string() + (k >= files.size() ? "_" + std::to_string(k / files.size()) : "");
    st.mesh_path = st.mesh_text = files[st.mesh_index];
    s.stones.push_back(st);
  }
  return s;
}

std::string rho(const std::optional<Rational>& x) {
  if (!x) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(4) << to_double(*x);
  return o.str();
}

void run(const std::string& name, const Scene& s, const Rational& pitch, AxisTurns turns) {
  double t_exact = 0;
  for (ProfileModel m : {ProfileModel::exact, ProfileModel::sampled}) {
    HeightmapPackOptions o;
    o.pitch = pitch;
    o.turns = turns;
    o.profile = m;
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    const HeightmapPackResult r = pack3d_heightmap(s, o);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const auto t1 = Clock::now();
    Certify3dOptions co;
    co.jobs = 2;
    const Certify3dReport c = certify3d(r.scene, co);
    const auto t2 = Clock::now();
    const double tp = std::chrono::duration<double>(t1 - t0).count();
    if (m == ProfileModel::exact) t_exact = tp;
    Rational ov = 0;
    for (const PairResult& p : c.pairs)
      if (p.relation == PairRelation::overlap) ov += p.intersection_volume;
    std::cout << "| " << name << " | " << to_string(m) << " | " << s.stones.size() << " | " << r.placed.size() << " | "
              << std::defaultfloat << to_double(pitch) << " | " << std::fixed << std::setprecision(2) << tp << " | " << cpu << " | "
              << std::chrono::duration<double>(t2 - t1).count() << " | "
              << (m == ProfileModel::sampled ? std::to_string(t_exact / tp).substr(0, 4) + "x" : std::string("")) << " | "
              << (c.feasible ? "feasible" : "infeasible") << " | " << rho(c.metrics.rho_honest) << " | " << rho(c.metrics.rho_bbox)
              << " | " << c.counts.overlapping_pairs << " | " << std::scientific << std::setprecision(3) << to_double(ov) << std::defaultfloat << " | " << c.counts.outside
              << " |" << std::endl;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  std::string set = "all", orient = "identity";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--set") && i + 1 < argc) set = argv[++i];
    else if (!std::strcmp(argv[i], "--orientations") && i + 1 < argc) orient = argv[++i];
    else {
      std::cerr << "usage: bench_pack3d_heightmap [--data DIR] [--set eth16|epfl60|eth30|eth60|all] [--orientations identity|z|all]\n";
      return 2;
    }
  }
  const AxisTurns turns = orient == "all" ? AxisTurns::all : orient == "z" ? AxisTurns::z : AxisTurns::identity;
  const auto eth = bench::objs(fs::path(data) / "eth1100_subset", 16);
  const auto epfl = bench::objs(fs::path(data) / "stones3d/epfl_stonepacking3d_ex19", 60);
  if (eth.empty() || epfl.empty()) {
    std::cerr << "data not found under " << data << "\n";
    return 1;
  }
  std::cout << "| set | profile | stones | placed | pitch | pack s | pack cpu s | certify3d s | exact/sampled | verdict | rho_honest | rho_bbox "
               "| overlapping pairs | overlap volume | outside |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  if (set == "eth16" || set == "all") run("eth16 (2x2 m)", make_scene(eth, 16, 2, 10), parse_exact("0.05"), turns);
  if (set == "epfl60" || set == "all") run("epfl60 (50x50 cm)", make_scene(epfl, 60, 50, 200), 1, turns);
  if (set == "eth30" || set == "all") run("eth30 (2.5x2.5 m)", make_scene(eth, 30, parse_exact("2.5"), 10), parse_exact("0.05"), turns);
  if (set == "eth60" || set == "all") run("eth60 (3x3 m)", make_scene(eth, 60, 3, 10), parse_exact("0.05"), turns);
  return 0;
}
