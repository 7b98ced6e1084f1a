// Private: the exact CGAL 3D operations certify3d needs, implemented in solid_ops_cgal.cpp (the only
// CGAL TU of src/pack3d). Number model: exact (CGAL Epeck, FT = mpq_class); inputs and outputs are
// exact Rational points. No CGAL type leaks through this header.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "packoracle/mesh.hpp"

namespace packoracle::detail3d {

// Point-in-closed-solid classifier (CGAL Side_of_triangle_mesh over Epeck: exact ray parity).
class ExactSolid {
 public:
  explicit ExactSolid(const Mesh& m);
  ~ExactSolid();
  ExactSolid(ExactSolid&&) noexcept;
  ExactSolid& operator=(ExactSolid&&) noexcept;
  // +1 strictly inside, 0 on the surface, −1 strictly outside.
  int side(const Point3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SolidIntersection {
  bool surfaces_meet = false;   // the two closed surfaces share at least one point
  Rational volume;              // exact volume of A ∩ B
  std::optional<Point3> witness;  // strictly inside A and B, verified exactly (iff volume > 0)
};

// Exact A ∩ B for two closed, outward, self-intersection-free triangle meshes (any number of
// shells; unused vertices are ignored). Method (docs/certify3d.md §pairs): Epeck do_intersect; if
// the surfaces meet, corefine copies; then sum the signed tetrahedra of the patches of A inside B,
// of B inside A, and of A on ∂B with the same orientation (each patch — a whole shell when the
// surfaces do not meet — classified exactly at a face centroid). With want_witness, an exact
// witness is constructed whenever the volume is positive (no search, no iteration cap).
SolidIntersection intersect_solids(const Mesh& a, const Mesh& b, bool want_witness = true);

// Exact vol(S_0 ∪ … ∪ S_k) of closed, outward, self-intersection-free meshes without building the
// union mesh (so it need not be a manifold; issue #14 item 8): every pair whose surfaces meet is
// corefined; a face of S_i counts (signed tetrahedron) iff its centroid is inside no other S_j, and
// every S_j whose surface contains it has a coplanar face of the same orientation there, and i is
// the smallest such index (face-to-face contact of opposite orientation is interior to the union).
Rational union_volume(const std::vector<Mesh>& solids);

// Second, independent exact method (for cross-checks in tests): CGAL's
// corefine_and_compute_intersection on Epeck, then the exact signed volume of the output mesh.
// nullopt when CGAL cannot build the output as a 2-manifold (e.g. A ∩ B pinched along an edge).
std::optional<Rational> intersection_volume_boolean(const Mesh& a, const Mesh& b);

// Exact surface–surface intersection test only (closed triangles; touching counts).
bool surfaces_intersect(const Mesh& a, const Mesh& b);

}  // namespace packoracle::detail3d
