// Private: exact vertical drop (first contact under the translation (0,0,−t), t ≥ 0) between two
// closed triangle meshes, from exact contact events (docs/certify3d.md §drop, issue #4).
// Number model: exact rationals; doubles only in conservative (outward-rounded) bbox filters.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh.hpp"
#include "src/pack3d/pair_filter.hpp"

namespace packoracle::detail3d {

struct DBox {
  double lo[3], hi[3];
};

// Read-only view of a mesh with its edges, conservative double boxes and the exact xy-orientation
// of each face (0 = vertical face). Safe to share between threads.
struct MeshView {
  explicit MeshView(const Mesh& m);
  const Mesh* mesh;
  std::vector<std::array<std::uint32_t, 2>> edges;  // unique undirected edges, sorted
  std::vector<char> used;  // vertex referenced by a face (issue #14 item 3: others are not solid)
  std::vector<DBox> vbox, fbox, ebox;
  std::vector<Rational> face_det_xy;  // orient2d of the face's xy projection
  DBox box;
  Rational min_z, max_z;
  Rational volume;  // exact signed volume
  FilterMesh filter;  // fk images, for the separating-plane certificate (issue #12)
};

// Sorted distinct candidate times t in [0, stop) (all t ≥ 0 without stop) with the smallest event kind
// at each time: vertex (moving) over face (obstacle), face over vertex, edge–edge (including the
// endpoints of sliding contacts: collinear projections, vertical edges).
std::vector<std::pair<Rational, DropEvent>> drop_candidates(const MeshView& moving, const MeshView& obstacle,
                                                           const std::optional<Rational>& stop);

// First-contact time (< stop) of moving − t·e_z against obstacle (a solid, or the outside of a
// container mesh when complement). Precondition: no interior overlap at t = 0.
std::optional<DropHit> drop_time(const MeshView& moving, const MeshView& obstacle, bool complement,
                                 const std::optional<Rational>& stop);

}  // namespace packoracle::detail3d
