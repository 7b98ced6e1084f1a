// packoracle/proxy_check.hpp — exact check of a convex-decomposition collision proxy (issue #4).
// Number model: exact rationals. The union of the pieces is a CGAL corefinement Boolean on
// Surface_mesh<Epeck> (src/geom3d/proxy_cgal.cpp); vol(mesh ∩ union) is the exact corefinement
// patch sum of certify3d (no manifold result needed); all volumes are exact signed-tetrahedra sums.
#pragma once
#include <string>
#include <vector>

#include "packoracle/json_io.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {

struct ProxyPieceReport {
  Rational volume;         // exact volume of the piece
  Rational hull_volume;    // exact volume of its convex hull
  bool convex = false;     // hull_volume == volume (the piece is a valid solid inside its hull)
};

struct ProxyReport {
  Rational mesh_volume;
  Rational union_volume;    // vol(∪ pieces)
  Rational missed_volume;   // vol(mesh \ ∪ pieces): collisions the proxy misses
  Rational false_volume;    // vol(∪ pieces \ mesh): collisions the proxy invents
  std::vector<ProxyPieceReport> pieces;
  bool all_convex = false;
};

// Every input must be a valid closed solid (require_valid_solid; item = -1 for the mesh, piece
// index for a piece). Throws resource_limit if the union of several pieces is not a manifold.
ProxyReport proxy_check(const Mesh& mesh, const std::vector<Mesh>& pieces);
OrderedJson to_json(const ProxyReport& r);

// Exact Booleans of valid closed solids (CGAL corefinement, Epeck); result is exact.
Mesh mesh_union(const Mesh& a, const Mesh& b);
Mesh mesh_difference(const Mesh& a, const Mesh& b);
Mesh mesh_intersection(const Mesh& a, const Mesh& b);
Mesh convex_hull(const Mesh& m);

}  // namespace packoracle
