// A closed, outward axis-aligned box whose six faces are each meshed as an n×n grid (2 triangles per
// cell: 12·n² faces), shared by the certify3d scaling benchmark and tests (issue #12, sliding contacts).
#pragma once
#include <map>
#include <tuple>

#include "packoracle/mesh.hpp"

namespace packoracle::test {

inline Mesh grid_box_mesh(const Point3& lo, const Point3& hi, int n) {
  Mesh m;
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.emplace(std::make_tuple(i, j, k), static_cast<std::uint32_t>(m.vertices.size()));
    if (fresh)
      m.vertices.push_back({lo.x + (hi.x - lo.x) * ratio(i, n), lo.y + (hi.y - lo.y) * ratio(j, n),
                            lo.z + (hi.z - lo.z) * ratio(k, n)});
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;  // u × v = +e_a
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int di, int dj) {
            int c[3];
            c[a] = side * n, c[u] = i + di, c[v] = j + dj;
            return vertex(c[0], c[1], c[2]);
          };
          const std::uint32_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          if (side) m.faces.push_back({p00, p10, p11}), m.faces.push_back({p00, p11, p01});
          else m.faces.push_back({p00, p11, p10}), m.faces.push_back({p00, p01, p11});
        }
    }
  return m;
}

}  // namespace packoracle::test
