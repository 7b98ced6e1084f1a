// Private: conversions between packoracle's exact 3D types (mesh.hpp) and CGAL Epeck, the one copy
// shared by the 3D *_cgal.cpp files (the 3D counterpart of src/geom2d/cgal_convert.hpp; issue #14
// "one copy of each primitive"). Include only from *_cgal.cpp translation units.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>

#include <type_traits>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle::cgal3 {

using K = CGAL::Epeck;  // = Exact_predicates_exact_constructions_kernel
using P3 = K::Point_3;
using SM = CGAL::Surface_mesh<P3>;
static_assert(std::is_same<CGAL::Exact_rational, mpq_class>::value, "CGAL must use GMPXX");

inline P3 to_cgal(const Point3& p) { return P3(K::FT(p.x), K::FT(p.y), K::FT(p.z)); }

// The halfedge mesh of a triangle mesh; a face that cannot be added is a typed error.
inline SM to_sm(const Mesh& m) {
  SM sm;
  std::vector<SM::Vertex_index> vs;
  vs.reserve(m.vertices.size());
  for (const Point3& p : m.vertices) vs.push_back(sm.add_vertex(to_cgal(p)));
  for (const auto& f : m.faces)
    if (sm.add_face(vs[f[0]], vs[f[1]], vs[f[2]]) == SM::null_face())
      throw Error(ErrorCode::mesh_non_manifold, "face cannot be added to a halfedge mesh (non-manifold)");
  return sm;
}

}  // namespace packoracle::cgal3
