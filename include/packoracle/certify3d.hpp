// packoracle/certify3d.hpp — exact certification of a 3D stone packing (§2, issue #4).
// Number model: exact rationals everywhere; every relation, containment and drop distance is decided
// by exact predicates (GMP / CGAL Epeck inside src/pack3d/solid_ops_cgal.cpp). Doubles appear only
// beside exact values in the output document. Output is byte-identical for every --jobs value.
// The report is self-contained (ids, mesh names, pose deviations, counts): the writers in
// packoracle/certify3d_json.hpp need nothing else.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle {

enum class PairRelation { separate, touching, overlap, unchecked };  // unchecked: a stone is invalid
const char* to_string(PairRelation r);

// Kinds of the contact event that ends a vertical drop (docs/certify3d.md §drop).
enum class DropEvent { floor, vertex_face, face_vertex, edge_edge, overlap, none };
const char* to_string(DropEvent e);

struct StoneResult {
  std::string id;
  bool id_is_number = false;         // the scene gave the id as an integer (written back as one)
  std::string mesh;                  // the mesh file as written in the scene
  bool mesh_valid = false;
  std::optional<Error> mesh_error;   // part A's typed error when !mesh_valid
  bool rigid = true;
  Rational orthonormality_deviation;  // of the pose: max_ij |(RᵀR − I)_ij| (0 when rigid)
  Rational det_minus_one;             // of the pose: det R − 1
  Rational volume;                   // exact volume of the placed stone
  Box3 bbox;                         // of the placed stone
  bool inside = false;
  std::optional<Rational> drop_distance;  // nullopt = falls forever (no obstacle below)
  DropEvent drop_event = DropEvent::none;
  std::optional<std::size_t> drop_against;  // index of the other stone, if a stone stops it
  bool drop_against_container = false;      // a mesh container's surface stops it
};

struct PairResult {
  std::size_t a = 0, b = 0;  // stone indices, a < b
  PairRelation relation = PairRelation::separate;
  Rational intersection_volume;
  std::optional<Point3> witness;  // strictly inside both (overlap only), verified exactly
};

struct Metrics {
  Rational used_height;      // H = max z over all placed vertices − floor z
  Rational floor_area;       // container floor (box: (max−min) in x·y; mesh: bbox x·y)
  Rational container_volume; // box volume or exact mesh volume
  Rational volume_sum, bbox_volume_sum;
  std::optional<Rational> rho_honest, rho_container, rho_bbox;  // nullopt when a denominator is 0
};

struct Certify3dOptions {
  unsigned jobs = 1;
};

struct Certify3dCounts {
  std::size_t stones = 0, pairs_checked = 0, overlapping_pairs = 0, touching_pairs = 0;
  std::size_t outside = 0, invalid = 0, not_rigid = 0;  // stones not inside / invalid mesh / not rigid
};

struct Certify3dReport {
  bool feasible = false;
  NumberModel numbers = NumberModel::decimal;  // the scene's number model
  bool container_is_mesh = false;
  std::string container_mesh;     // as written in the scene (container_is_mesh)
  Box3 container_box;             // the box, or the mesh container's bbox
  std::vector<StoneResult> stones;
  std::vector<PairResult> pairs;  // pairs whose closed bounding boxes meet, in (a, b) order
  Metrics metrics;
  std::size_t pairs_checked = 0;   // = pairs.size()
  Certify3dCounts counts;
};

// Writers (JSON, text): packoracle/certify3d_json.hpp.
Certify3dReport certify3d(const Scene& scene, const Certify3dOptions& options = {});

// Building blocks, exposed for tests (exact):
// Relation of two closed valid solids, exact intersection volume and witness. Identical copies
// (an exact sort) and pairs split by a face plane are settled without corefinement (issue #12;
// docs/certify3d.md §pairs 0b–0c).
PairResult classify_pair(const Mesh& a, const Mesh& b);
// The relation alone (issue #12): a proven floating-point filter first (docs/filtered_kernel.md §9),
// classify_pair only when it cannot tell; no intersection volume is computed for filtered pairs.
PairRelation pair_relation(const Mesh& a, const Mesh& b);
// First-contact time of `moving` translated by (0,0,−t), t ≥ 0, against the solid `obstacle`
// (obstacle_is_complement: the obstacle is the outside of a closed container mesh).
// nullopt = never. Precondition: interiors do not overlap at t = 0.
struct DropHit {
  Rational t;
  DropEvent event = DropEvent::none;
};
std::optional<DropHit> drop_against(const Mesh& moving, const Mesh& obstacle, bool obstacle_is_complement = false,
                                    const std::optional<Rational>& stop_at = std::nullopt);

}  // namespace packoracle
