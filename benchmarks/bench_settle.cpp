// bench_settle — exact settle + stability on real-stone piles (issue #10, "Benchmarks").
// Scenes: the "stack" scenes of bench_certify3d (half the stones on a floor grid, the other half
// above them, offset pitch/8), for the 16 ETH stones, the 60 EPFL stones, and 240 = the EPFL 60
// repeated 4× on a wider grid. Each: settle (lowest-first), then stability (μ = --friction, the
// lower stones and floor fixed = none: every stone free).
// Usage: bench_settle [--data DIR] [--friction MU] [--only NAME]
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "packoracle/mesh_check.hpp"
#include "packoracle/settle3d.hpp"
#include "packoracle/stability3d.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secs(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// bench_certify3d's stack layout (kept identical so the scenes are the same).
std::string stack_scene(const std::vector<std::string>& files, int cols, const Rational& lift, const Rational& wall) {
  std::vector<Box3> boxes;
  for (const std::string& f : files) boxes.push_back(bounding_box(read_mesh(f)));
  const std::size_t half = (files.size() + 1) / 2;
  Rational pitch = 0, layer_top = 0;
  for (const Box3& b : boxes) {
    pitch = std::max(pitch, Rational(b.max.x - b.min.x));
    pitch = std::max(pitch, Rational(b.max.y - b.min.y));
  }
  for (std::size_t i = 0; i < half; ++i) layer_top = std::max(layer_top, Rational(boxes[i].max.z - boxes[i].min.z));
  const long rows = static_cast<long>((half + cols - 1) / cols);
  std::string s = "{\"container\": {\"box\": {\"min\": [\"" + to_string(Rational(-wall)) + "\", \"" + to_string(Rational(-wall)) +
                  "\", 0], \"max\": [\"" + to_string(Rational(pitch * cols + wall)) + "\", \"" + to_string(Rational(pitch * rows + wall)) +
                  "\", \"" + to_string(Rational(wall * 4)) + "\"]}}, \"stones\": [";
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Box3& b = boxes[i];
    const bool upper = i >= half;
    const std::size_t k = upper ? i - half : i;
    const Rational off = upper ? Rational(pitch / 8) : Rational(0);
    const Rational x = pitch * static_cast<long>(k % cols) + off - (b.min.x + b.max.x) / 2;
    const Rational y = pitch * static_cast<long>(k / cols) + off - (b.min.y + b.max.y) / 2;
    const Rational z = -b.min.z + (upper ? Rational(layer_top + lift) : Rational(0));
    s += std::string(i ? ", " : "") + "{\"id\": \"" + std::to_string(i) + "_" + fs::path(files[i]).stem().string() +
         "\", \"mesh\": \"" + files[i] + "\", \"pose\": {\"translation\": [\"" + to_string(x) + "\", \"" + to_string(y) + "\", \"" +
         to_string(z) + "\"]}}";
  }
  return s + "]}";
}

void run(const std::string& name, const std::vector<std::string>& files, int cols, const Rational& lift, const Rational& wall,
         const Rational& mu) {
  if (files.empty()) {
    std::cout << "| " << name << " | data not found |\n";
    return;
  }
  Scene scene = read_scene_json(parse_json_exact(stack_scene(files, cols, lift, wall), name), "");
  auto t0 = Clock::now();
  const SettleReport sr = settle(scene);
  auto t1 = Clock::now();
  std::map<std::string, int> kinds;
  for (const Contact& c : sr.contacts) ++kinds[std::string(to_string(c.other)) + "/" + to_string(c.kind)];
  std::string ks;
  for (const auto& [k, v] : kinds) ks += (ks.empty() ? "" : " ") + k + ":" + std::to_string(v);
  StabilityOptions so;
  so.friction = mu;
  StabilityReport st;
  std::string verdict;
  auto t2 = Clock::now();
  try {
    st = stability(scene, so);
    verdict = to_string(st.verdict);
    if (!st.reason.empty() && st.verdict == StabilityVerdict::undecided) verdict += " (" + st.reason.substr(0, 60) + ")";
  } catch (const Error& e) {
    verdict = std::string("error: ") + e.message().substr(0, 80);
  }
  auto t3 = Clock::now();
  std::size_t moved = 0;
  for (const SettleStone& s : sr.stones) moved += sgn(s.drop) > 0;
  std::cout << std::fixed << std::setprecision(3) << "| " << name << " | " << scene.stones.size() << " | " << sr.rounds << " | "
            << (sr.fixpoint ? "yes" : "NO") << " | " << moved << " | " << secs(t0, t1) << " | " << secs(t0, t1) / std::max<std::size_t>(1, sr.rounds)
            << " | " << sr.contacts.size() << " (" << ks << ") | " << st.rows << "×" << st.columns << " | "
            << st.inscribed.seconds << " / " << st.circumscribed.seconds << " | " << secs(t2, t3) << " | " << verdict << " |\n";
}

std::vector<std::string> objs(const fs::path& dir, std::size_t max) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".obj") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.size() > max) out.resize(max);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = PACKORACLE_DATA_DEFAULT, only;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  Rational mu = parse_exact("0.6");
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--friction") && i + 1 < argc) mu = parse_exact(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else {
      std::cerr << "usage: bench_settle [--data DIR] [--friction MU] [--only NAME]\n";
      return 2;
    }
  }
  std::cout << "| pile | stones | rounds | fixpoint | moved | settle s | s/round | contacts (kind) | LP rows×cols | LP s (in / out) | stability s | verdict |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto eth = objs(fs::path(data) / "eth1100_subset", 16);
  const auto epfl = objs(fs::path(data) / "stones3d/epfl_stonepacking3d_ex19", 60);
  std::vector<std::string> epfl240;
  for (int r = 0; r < 4; ++r) epfl240.insert(epfl240.end(), epfl.begin(), epfl.end());
  if (only.empty() || only == "eth16") run("eth16 stack", eth, 4, parse_exact("0.05"), 4, mu);
  if (only.empty() || only == "epfl60") run("epfl60 stack", epfl, 6, parse_exact("0.5"), 60, mu);
  if (only.empty() || only == "epfl240") run("epfl240 stack", epfl.empty() ? epfl : epfl240, 12, parse_exact("0.5"), 240, mu);
  return 0;
}
