// The axis-aligned box [lo, hi] as a closed, outward-oriented 12-triangle mesh: the one test copy
// (proxy, pack3d heightmap and voxel tests).
#pragma once
#include "packoracle/mesh.hpp"

namespace packoracle::test {

inline Mesh box_mesh(const Point3& lo, const Point3& hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

}  // namespace packoracle::test
