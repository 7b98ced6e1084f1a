// packoracle/mesh_check.hpp — validity and exact mass properties of a triangle mesh (§2, issue #4).
// Number model: exact rationals throughout (volume = Σ signed tetrahedra det(a,b,c)/6, exact);
// self-intersection uses exact predicates (CGAL Epeck, inside src/geom3d/*_cgal.cpp only).
// Doubles appear only in the JSON beside exact values (writers: packoracle/mesh_check_json.hpp).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {

struct MeshCheckOptions {
  // --require-simple: genus ≠ 0, components ≠ 1 and unused vertices become errors.
  bool require_simple = false;
  // Run the exact self-intersection pass (always on in mesh-check; off only for callers that
  // have already checked the mesh).
  bool self_intersections = true;
  // At most this many offending faces/edges/pairs are listed in the report (counts are exact).
  std::size_t max_listed = 20;
};

struct MeshReport {
  std::size_t vertices = 0, faces = 0, edges = 0;  // edges = distinct undirected edges
  std::size_t used_vertices = 0;
  bool closed = false;       // every edge has exactly 2 incident faces (and ≥ 1 face)
  bool manifold = false;     // no edge with > 2 faces and every used vertex's link is one fan
  bool oriented = false;     // every 2-face edge is traversed once in each direction
  bool outward = false;      // each shell's exact signed volume has sign (−1)^depth (outer shells
                             // positive, cavities nested inside them negative): winding numbers 0/1
  long boundary_edges = 0, nonmanifold_edges = 0, nonmanifold_vertices = 0, orientation_conflicts = 0;
  long degenerate_faces = 0;  // repeated index or collinear corners (exact)
  long unused_vertices = 0;
  bool self_intersections_checked = false;
  long self_intersections = 0;              // intersecting face pairs (beyond shared vertices/edges)
  long self_intersections_nonadjacent = 0;  // ... of those, pairs sharing no vertex index
  long components = 0;                      // face components (faces joined through shared vertices)
  long cavities = 0;                        // inward shells nested at odd depth (voids of the solid)
  long euler_characteristic = 0;            // V_used − E + F
  std::optional<long> genus;                // Σ (2 − χ_c)/2 over components; only if closed+manifold+oriented
  Rational volume;                          // exact signed volume (positive = outward)
  std::vector<Rational> component_volumes;
  Point3 center_of_mass;                    // of the solid (valid only if volume ≠ 0)
  Box3 bbox;                                // of the used vertices (all vertices if none used)
  // first offenders (face indices / vertex index pairs), at most max_listed each
  std::vector<std::pair<long, long>> first_boundary_edges, first_nonmanifold_edges, first_conflict_edges;
  std::vector<long> first_nonmanifold_vertices, first_degenerate_faces, first_unused_vertices;
  std::vector<std::pair<long, long>> first_self_intersecting_pairs;  // face index pairs
  bool valid = false;
  std::optional<Error> error;  // the first failed check (typed), when !valid
};

MeshReport check_mesh(const Mesh& m, const MeshCheckOptions& options = {});
// Exact signed volume Σ det(a,b,c)/6 (positive for an outward closed mesh).
Rational mesh_volume(const Mesh& m);
// Exact centre of mass of the solid (uniform density); throws invalid_argument if volume is 0.
Point3 center_of_mass(const Mesh& m);
// Exact bounding box of the vertices referenced by faces (all vertices if there are no faces).
Box3 bounding_box(const Mesh& m);
// Throws the typed error of check_mesh (with item = `item`, vertex = offending vertex) unless the
// mesh is a valid solid (default options).
void require_valid_solid(const Mesh& m, long item);

// Self-intersection pass alone (exact; box broad phase): intersecting face pairs, sorted.
// Degenerate faces are skipped (check_mesh reports them separately).
std::vector<std::pair<long, long>> self_intersecting_pairs(const Mesh& m);

}  // namespace packoracle
