// packoracle/proxy_check.hpp — exact check of a convex-decomposition collision proxy (issue #4).
// Number model: exact rationals. vol(∪ pieces) and vol(mesh ∪ pieces) are exact corefinement patch
// sums over Surface_mesh<Epeck> (src/pack3d/solid_ops_cgal.cpp; no Boolean result mesh, so no
// manifold is needed); all volumes are exact signed-tetrahedra sums.
#pragma once
#include <string>
#include <vector>

#include "packoracle/mesh.hpp"

namespace packoracle {

struct ProxyPieceReport {
  Rational volume;         // exact volume of the piece
  Rational hull_volume;    // exact volume of its convex hull
  bool convex = false;     // hull_volume == volume (the piece is a valid solid inside its hull)
};

// exact: no missed and no false volume, all pieces convex; conservative: only false volume;
// unsafe: missed volume > 0 or a piece is not convex.
enum class ProxyVerdict { exact, conservative, unsafe };
const char* to_string(ProxyVerdict v);

struct ProxyReport {
  Rational mesh_volume;
  Rational union_volume;    // vol(∪ pieces)
  Rational missed_volume;   // vol(mesh \ ∪ pieces): collisions the proxy misses
  Rational false_volume;    // vol(∪ pieces \ mesh): collisions the proxy invents
  std::vector<ProxyPieceReport> pieces;
  bool all_convex = false;
  ProxyVerdict verdict = ProxyVerdict::unsafe;
};

// Every input must be a valid closed solid (require_valid_solid; item = -1 for the mesh, piece
// index for a piece).
// Writers: packoracle/proxy_json.hpp.
ProxyReport proxy_check(const Mesh& mesh, const std::vector<Mesh>& pieces);

// Exact Booleans of valid closed solids (CGAL corefinement, Epeck); result is exact. Throws
// resource_limit when the result is not a manifold (e.g. solids touching along an edge only).
Mesh mesh_union(const Mesh& a, const Mesh& b);
Mesh mesh_difference(const Mesh& a, const Mesh& b);
Mesh mesh_intersection(const Mesh& a, const Mesh& b);
Mesh convex_hull(const Mesh& m);

}  // namespace packoracle
