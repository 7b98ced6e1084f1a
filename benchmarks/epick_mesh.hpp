// The float peer's mesh: a packoracle Mesh rounded to binary64 as a CGAL Epick Surface_mesh (the
// `do_intersect` peer of bench_certify3d and bench_certify3d_scaling).
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "packoracle/mesh.hpp"

namespace bench {

using EK = CGAL::Epick;
using ESM = CGAL::Surface_mesh<EK::Point_3>;

inline ESM to_epick(const packoracle::Mesh& m) {
  ESM sm;
  std::vector<ESM::Vertex_index> v;
  for (const packoracle::Point3& p : m.vertices)
    v.push_back(sm.add_vertex(EK::Point_3(packoracle::to_double(p.x), packoracle::to_double(p.y), packoracle::to_double(p.z))));
  for (const auto& f : m.faces) sm.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return sm;
}

}  // namespace bench
