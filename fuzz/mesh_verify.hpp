// fuzz/mesh_verify.hpp — independent re-check of a MeshReport (fuzz_mesh_check and the mesh readers):
// edge/boundary/Euler counts recomputed from the face list with std::map, the exact volume of a
// mesh whose faces form a 2-cycle (every edge used equally often in both directions) recomputed about
// another origin (vertex 0; the sum is origin-independent only then), and `valid` implies every
// property it summarises.
#pragma once
#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "fuzz/fuzz_common.hpp"
#include "packoracle/mesh_check.hpp"

namespace fuzz {

inline packoracle::Rational det3(const packoracle::Point3& a, const packoracle::Point3& b, const packoracle::Point3& c,
                                 const packoracle::Point3& o) {
  const packoracle::Rational ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z, bx = b.x - o.x, by = b.y - o.y,
                             bz = b.z - o.z, cx = c.x - o.x, cy = c.y - o.y, cz = c.z - o.z;
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

inline void verify_mesh_report(const packoracle::Mesh& m, const packoracle::MeshReport& r) {
  using namespace packoracle;
  FUZZ_CHECK(r.vertices == m.vertices.size() && r.faces == m.faces.size(), "vertex/face counts");
  if (r.degenerate_faces == 0 && !m.faces.empty()) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges, balance;  // balance: #(a→b) − #(b→a), a < b
    std::set<uint32_t> used;
    for (const auto& f : m.faces)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = f[k], b = f[(k + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
        balance[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
        used.insert(a);
      }
    bool cycle = true;  // the faces form a 2-cycle: Σ det is then independent of the origin
    for (const auto& e : balance) cycle = cycle && e.second == 0;
    long boundary = 0, over = 0;
    for (const auto& e : edges) boundary += e.second == 1, over += e.second > 2;
    FUZZ_CHECK(r.edges == edges.size(), "distinct edge count");
    FUZZ_CHECK(r.used_vertices == used.size(), "used vertex count");
    FUZZ_CHECK(r.boundary_edges == boundary && r.nonmanifold_edges == over, "boundary / non-manifold edge counts");
    FUZZ_CHECK(r.closed == (boundary == 0), "closed flag (docs/geom3d.md: every edge has >= 2 faces)");
    FUZZ_CHECK(r.euler_characteristic == static_cast<long>(used.size()) - static_cast<long>(edges.size()) +
                                             static_cast<long>(m.faces.size()),
               "Euler characteristic");
    if (cycle) {
      Rational v = 0;
      for (const auto& f : m.faces) v += det3(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]], m.vertices[0]);
      FUZZ_CHECK(v / 6 == r.volume, "volume differs from the sum about vertex 0 (closed mesh)");
    }
  }
  if (r.valid)
    FUZZ_CHECK(r.closed && r.manifold && r.oriented && r.outward && r.self_intersections_checked &&
                   r.self_intersections == 0 && r.degenerate_faces == 0 && r.volume > 0 && !r.error,
               "valid mesh report contradicts its own checks");
  else
    FUZZ_CHECK(r.error.has_value(), "invalid mesh without a typed error");
  for (const auto& p : r.first_self_intersecting_pairs)
    FUZZ_CHECK(p.first >= 0 && p.second > p.first && static_cast<size_t>(p.second) < m.faces.size(), "face pair index");
}

}  // namespace fuzz
