// Private: the floating-point filter in front of certify3d's exact pair classification (issue #12;
// docs/filtered_kernel.md §8–9). It only ever answers what the proven fk bounds certify; every other
// pair goes to the exact corefinement path (solid_ops_cgal.cpp). Number model: images (double +
// proven error bound) of exact Rational vertices, through src/core/filtered_kernel.hpp.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "packoracle/mesh.hpp"
#include "src/core/filtered_kernel.hpp"

namespace packoracle::detail3d {

// Images of a mesh, computed once per stone.
struct FilterMesh {
  std::vector<fk::FVec3> v;                  // vertex images
  std::vector<std::array<double, 6>> fbox;   // per face: outward box {lo x, y, z, hi x, y, z}
  std::vector<fk::FVec3> normal;             // per face: image of (v1 − v0) × (v2 − v0)
  std::array<double, 6> box{};               // join of the face boxes (contains the surface)
  std::vector<std::uint32_t> component;      // per vertex: its face-connected component (or ~0u)
  std::uint32_t components = 0;
};
FilterMesh filter_mesh(const Mesh& m);

enum class FilterVerdict { separate, overlap, unknown };
// For two closed, valid (outward, manifold, self-intersection-free) solids:
//   separate — the closed solids are disjoint (proved: every near triangle pair is split by a face
//              plane, and every component of each surface has a vertex outside the other's box);
//   overlap  — the interiors meet (proved: an edge of one surface crosses the open triangle of the
//              other transversally);
//   unknown  — decide exactly.
FilterVerdict filter_pair(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb);

}  // namespace packoracle::detail3d
