// packoracle/heightmap_check.hpp — exact column profile of a solid against a sampled heightmap
// (§2.1, issue #4). Number model: exact rationals; each triangle is clipped exactly against each
// closed grid cell [i h,(i+1) h] × [j h,(j+1) h] (absolute grid, origin at 0).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/json_io.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {

struct HeightCell {
  long i = 0, j = 0;              // cell [i h,(i+1) h] × [j h,(j+1) h]
  Rational bottom, top;           // exact B(m), T(m) of the solid over the closed cell
  std::optional<Rational> sampled_bottom, sampled_top;  // B_s, T_s (none: no sample in the cell)
  Rational deficit;               // max(B_s − B, T − T_s, 0); T − B if there is no sample
  bool conservative() const { return sampled_bottom && deficit == 0; }
};

struct HeightmapReport {
  Rational pitch;
  long i_min = 0, i_max = 0, j_min = 0, j_max = 0;  // cell index ranges (inclusive)
  std::vector<HeightCell> cells;   // every cell the solid meets, ordered by (j, i)
  long cells_with_solid = 0, non_conservative = 0, cells_without_sample = 0;
  Rational worst_deficit;          // max deficit (0 if conservative everywhere)
  std::optional<std::size_t> worst_cell;  // index into cells
};

// `mesh` should be a valid solid (the CLI checks it first). pitch > 0.
HeightmapReport heightmap_check(const Mesh& mesh, const Rational& pitch);
// {"pitch", "grid", "cells_with_solid", "non_conservative", "worst_deficit", "cells": [only the
//  non-conservative ones unless all_cells]}
OrderedJson to_json(const HeightmapReport& r, bool all_cells = false);
// A grid of coloured cells: green conservative, red shade ∝ deficit, white no solid.
std::string heightmap_svg(const HeightmapReport& r);

}  // namespace packoracle
