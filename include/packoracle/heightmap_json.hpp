// packoracle/heightmap_json.hpp — writers of the typed HeightmapReport (issue #9; keys in
// docs/geom3d.md): JSON and the SVG deficit map.
// Number model: exact rationals as "p/q" strings, `_double` companions for display.
#pragma once
#include <optional>
#include <string>

#include "packoracle/heightmap_check.hpp"
#include "packoracle/mesh_json.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle {

// {"pitch", "grid", "cells_with_solid", "non_conservative", "worst_deficit", "cells": [only the
//  non-conservative ones unless all_cells]}
OrderedJson to_json(const HeightmapReport& r, bool all_cells = false);
// The document of `packoracle heightmap-check`: {"verdict", "file", "numbers", "pose"} + to_json(r);
// "pose" is pose_json(*pose) or null.
OrderedJson heightmap_check_document(const HeightmapReport& r, const std::string& file, NumberModel numbers,
                                     const std::optional<Pose>& pose, bool all_cells);
// A grid of coloured cells: green conservative, red shade ∝ deficit, blue no sample.
std::string heightmap_svg(const HeightmapReport& r);

}  // namespace packoracle
