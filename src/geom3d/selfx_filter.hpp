// Private: the floating-point filter in front of the exact triangle-pair tests of mesh-check's
// self-intersection pass (issue #12; soundness: docs/filtered_kernel.md §10). Every answer other
// than kUnknown is proven by fk's bounds; kUnknown pairs are decided exactly (selfx_cgal.cpp).
// Number model: vertex images fk::approx of the exact rationals (|v − x| ≤ e).
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "packoracle/mesh.hpp"
#include "src/core/filtered_kernel.hpp"

namespace packoracle::selfx {

enum class Answer { miss, hit, unknown };
using Face = std::array<std::uint32_t, 3>;

struct Images {
  std::vector<fk::FVec3> v;       // vertex images
  std::vector<fk::FVec3> normal;  // per face: image of (b − a) × (c − a), (a, b, c) = the face's corners
  std::vector<std::int8_t> axis;  // per face: coordinate with the largest |normal| image (projection axis)
};

// Vertex images; face normals and axes for every face (degenerate ones included, unused).
Images images(const Mesh& m);
// Degenerate-face filter: false if the exact cross product is certified nonzero, else true (= ask exact).
bool maybe_collinear(const Images& im, std::size_t face);
// The adjacency rules of selfx_cgal.cpp, filtered. `shared` = number of shared vertex indices (0..2);
// for shared == 1, ia / ib are the corners of a / b holding the shared vertex.
Answer pair(const Images& im, const Mesh& m, std::size_t fa, std::size_t fb, int shared, int ia, int ib);

// The same pass with the filter off (every candidate pair decided by Epeck): the tests' oracle.
std::vector<std::pair<long, long>> pairs_unfiltered(const Mesh& m);

// Counts of the last self_intersecting_pairs call (benchmark only; per thread).
struct Stats {
  long candidates = 0, exact = 0;  // box pairs, pairs decided by the exact path
};
extern thread_local Stats g_stats;

}  // namespace packoracle::selfx
