// packoracle/certify3d.hpp — exact certification of a 3D stone packing (§2, issue #4).
// Number model: exact rationals everywhere; every relation, containment and drop distance is decided
// by exact predicates (GMP / CGAL Epeck inside src/pack3d/solid_ops_cgal.cpp). Doubles appear only
// beside exact values in the output document. Output is byte-identical for every --jobs value.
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
  bool mesh_valid = false;
  std::optional<Error> mesh_error;   // part A's typed error when !mesh_valid
  bool rigid = true;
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

struct Certify3dReport {
  bool feasible = false;
  std::vector<StoneResult> stones;
  std::vector<PairResult> pairs;  // pairs whose closed bounding boxes meet, in (a, b) order
  Metrics metrics;
  std::size_t pairs_checked = 0;   // = pairs.size()
};

Certify3dReport certify3d(const Scene& scene, const Certify3dOptions& options = {});
// Output document of `packoracle certify3d` (keys in docs/certify3d.md).
OrderedJson to_json(const Certify3dReport& r, const Scene& scene);
std::string to_text(const Certify3dReport& r, const Scene& scene);

// Building blocks, exposed for tests (exact):
// Relation of two closed valid solids, exact intersection volume and witness.
PairResult classify_pair(const Mesh& a, const Mesh& b);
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
