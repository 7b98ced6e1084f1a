// Test builders shared by the 3D tests: the box mesh (proxy, pack3d heightmap and voxel tests) and
// the scene of unplaced stones the packers start from.
#pragma once
#include <string>
#include <vector>

#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle::test {

inline Mesh box_mesh(const Point3& lo, const Point3& hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// The identity pose (R = I, t = 0).
inline Pose identity_pose() {
  Pose p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.rotation[i][j] = i == j ? 1 : 0;
  p.translation = {0, 0, 0};
  return p;
}

// A box container and one stone s<k> per mesh (validated as a solid: the fixtures themselves must
// be), at the identity pose, as the packers receive them.
inline Scene stones_scene(const Box3& box, const std::vector<Mesh>& meshes) {
  Scene s;
  s.box = box;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    require_valid_solid(meshes[k], static_cast<long>(k));
    s.meshes.push_back(meshes[k]);
    s.mesh_paths.push_back("m" + std::to_string(k) + ".obj");
    SceneStone st;
    st.id = "s" + std::to_string(k);
    st.mesh_path = st.mesh_text = s.mesh_paths.back();
    st.mesh_index = k;
    st.pose = identity_pose();
    st.placed = meshes[k];
    s.stones.push_back(st);
  }
  return s;
}

}  // namespace packoracle::test
