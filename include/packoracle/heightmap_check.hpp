// packoracle/heightmap_check.hpp — exact column profile of a solid against a sampled heightmap
// (§2.1, issue #4). Number model: exact rationals; each triangle is clipped exactly against each
// closed grid cell [i h,(i+1) h] × [j h,(j+1) h] (absolute grid, origin at 0).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/mesh.hpp"

namespace packoracle {

// Why a cell is not conservative (the sampled profile misses the solid below, above, or both).
enum class DeficitKind { conservative, no_sample, bottom, top, bottom_and_top };
const char* to_string(DeficitKind k);

struct HeightCell {
  long i = 0, j = 0;              // cell [i h,(i+1) h] × [j h,(j+1) h]
  Rational bottom, top;           // exact B(m), T(m) of the solid over the closed cell
  std::optional<Rational> sampled_bottom, sampled_top;  // B_s, T_s (none: no sample in the cell)
  Rational deficit;               // max(B_s − B, T − T_s, 0); T − B if there is no sample
  bool conservative() const { return sampled_bottom && deficit == 0; }
  DeficitKind kind() const {
    if (!sampled_bottom) return DeficitKind::no_sample;
    const bool b = *sampled_bottom > bottom, t = *sampled_top < top;
    return b && t ? DeficitKind::bottom_and_top : b ? DeficitKind::bottom : t ? DeficitKind::top : DeficitKind::conservative;
  }
};

struct HeightmapReport {
  Rational pitch;
  long i_min = 0, i_max = 0, j_min = 0, j_max = 0;  // cell index ranges (inclusive)
  std::vector<HeightCell> cells;   // every cell the solid meets, ordered by (j, i)
  long cells_with_solid = 0, non_conservative = 0, cells_without_sample = 0;
  Rational worst_deficit;          // max deficit (0 if conservative everywhere)
  std::optional<std::size_t> worst_cell;  // index into cells
  bool conservative = true;        // non_conservative == 0: the verdict
};

// The profile primitives (one copy; heightmap-check and pack3d heightmap, issue #11 §2.1). Grid: the
// closed cells [i h,(i+1) h] × [j h,(j+1) h] over the xy bbox of the used vertices (pitch h > 0, else
// invalid_argument; a mesh without faces is mesh_open).
struct ColumnGrid {
  long i_min = 0, i_max = 0, j_min = 0, j_max = 0;  // inclusive
};
struct ColumnCell {
  long i = 0, j = 0;
  Rational bottom, top;  // min / max z over the cell
};
ColumnGrid column_grid(const Mesh& mesh, const Rational& pitch);
// EXACT: every closed cell the surface meets, with the true min / max z of the solid over it; by (j, i).
std::vector<ColumnCell> exact_column_profile(const Mesh& mesh, const Rational& pitch);
// SAMPLED (what a fast packer computes): every closed cell containing a sample (used vertices, triangle
// centroids, cell centres inside a non-vertical triangle's xy projection), min / max sample z; by (j, i).
std::vector<ColumnCell> sampled_column_profile(const Mesh& mesh, const Rational& pitch);

// `mesh` should be a valid solid (the CLI checks it first). pitch > 0.
// Writers (JSON, SVG): packoracle/heightmap_json.hpp.
HeightmapReport heightmap_check(const Mesh& mesh, const Rational& pitch);

}  // namespace packoracle
