// The stone sets (objs) and the "stack" scenes of the 3D benchmarks: half the stones on a
// non-overlapping floor grid, the other half `lift` above the first layer's top, offset pitch/8.
// Used by bench_certify3d, bench_bullet_settle, bench_settle_stability and the pack3d benchmarks.
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "packoracle/json_io.hpp"
#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d_json.hpp"

namespace bench {

inline std::vector<std::string> objs(const std::filesystem::path& dir, std::size_t max) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".obj") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.size() > max) out.resize(max);
  return out;
}

// files may repeat (a 240-stone pile by repetition); ids are the stems with the copy number appended.
inline std::string stack_scene_json(const std::vector<std::string>& files, int cols, const packoracle::Rational& lift,
                                    const packoracle::Rational& wall, std::size_t copies = 1) {
  using packoracle::Rational;
  using packoracle::to_string;
  std::vector<std::string> all;
  for (std::size_t c = 0; c < copies; ++c) all.insert(all.end(), files.begin(), files.end());
  std::vector<packoracle::Box3> boxes;
  for (const std::string& f : files) boxes.push_back(packoracle::bounding_box(packoracle::read_mesh(f)));
  const std::size_t half = (all.size() + 1) / 2;
  Rational pitch = 0, layer_top = 0;
  for (const auto& b : boxes) pitch = std::max({pitch, Rational(b.max.x - b.min.x), Rational(b.max.y - b.min.y)});
  for (std::size_t i = 0; i < half; ++i) {
    const auto& b = boxes[i % files.size()];
    layer_top = std::max(layer_top, Rational(b.max.z - b.min.z));
  }
  const long rows = static_cast<long>((half + cols - 1) / cols);
  std::string s = "{\"container\": {\"box\": {\"min\": [\"" + to_string(Rational(-wall)) + "\", \"" + to_string(Rational(-wall)) +
                  "\", 0], \"max\": [\"" + to_string(Rational(pitch * cols + wall)) + "\", \"" + to_string(Rational(pitch * rows + wall)) +
                  "\", \"" + to_string(Rational(wall * 4)) + "\"]}}, \"stones\": [";
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& b = boxes[i % files.size()];
    const bool upper = i >= half;
    const std::size_t k = upper ? i - half : i;
    const Rational off = upper ? Rational(pitch / 8) : Rational(0);
    const Rational x = pitch * static_cast<long>(k % cols) + off - (b.min.x + b.max.x) / 2;
    const Rational y = pitch * static_cast<long>(k / cols) + off - (b.min.y + b.max.y) / 2;
    const Rational z = -b.min.z + (upper ? Rational(layer_top + lift) : Rational(0));
    std::string id = std::filesystem::path(all[i]).stem().string();
    if (copies > 1) id += "_" + std::to_string(i / files.size());
    s += std::string(i ? ", " : "") + "{\"id\": \"" + id + "\", \"mesh\": \"" + all[i] + "\", \"pose\": {\"translation\": [\"" +
         to_string(x) + "\", \"" + to_string(y) + "\", \"" + to_string(z) + "\"]}}";
  }
  return s + "]}";
}

}  // namespace bench
