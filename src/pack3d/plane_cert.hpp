// Private: exact shortcuts in front of certify3d's corefinement (issue #12, "sliding contacts and
// identical copies no worse than F log F in faces"; docs/certify3d.md §pairs 0b–0c).
// Number model: exact rationals; the fk images of pair_filter.hpp only filter (docs/filtered_kernel.md).
#pragma once
#include <optional>

#include "packoracle/mesh.hpp"
#include "src/pack3d/pair_filter.hpp"

namespace packoracle::detail3d {

// The two meshes bound the same solid: the same oriented triangles (each face's vertex cycle up to
// rotation, faces in any order; unused vertices are ignored), compared exactly after a sort.
bool same_solid(const Mesh& a, const Mesh& b);

// A point strictly inside the closed valid solid m, constructed (no search): a face centroid c moved
// along the inward normal by half the distance to the next face the ray meets. nullopt when the ray
// of every face lies in the plane of another face (the caller falls back to the corefinement path).
std::optional<Point3> interior_point(const Mesh& m);

// An exact plane h(x) = n·x − d = 0 with a ⊂ {h ≤ 0} and b ⊂ {h ≥ 0} (so the interiors are disjoint).
struct SeparatingPlane {
  Point3 n;
  Rational d;
};
// Candidates: the distinct exact planes of the faces of either mesh whose boxes meet the other
// mesh's box, most shared first; each is tested exactly (fk first) on all used vertices of both,
// within a budget of 16·(|Va| + |Vb|) vertex tests (then nullopt: decide by corefinement).
// down_only: only planes that also separate a − t·e_z from b for every t ≥ 0 (n_z ≥ 0).
std::optional<SeparatingPlane> separating_plane(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb,
                                                bool down_only = false);

// With a and b on the two sides of p: do the closed solids meet? (They can only meet on p: the
// pieces of faces of each lying on p, an exact 2D problem with box culling.)
bool meet_on_plane(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb, const SeparatingPlane& p);

}  // namespace packoracle::detail3d
