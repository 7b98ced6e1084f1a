// packoracle/pack3d_heightmap_json.hpp — the `pack3d heightmap` report (issue #11; docs/pack3d.md),
// written from the typed HeightmapPackResult and the certify3d report of its packed scene
// (src/io/3d/pack3d_heightmap_json.cpp). Numbers: exact "p/q" strings with a double beside them.
#pragma once
#include "packoracle/certify3d.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/pack3d_heightmap.hpp"

namespace packoracle {

// `input`: the stones document the packer read (ids of unplaced / untried stones).
OrderedJson to_json(const HeightmapPackResult& r, const Scene& input, const HeightmapPackOptions& options,
                    const Certify3dReport& certificate);

}  // namespace packoracle
