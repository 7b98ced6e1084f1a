// packoracle/pack3d_voxel_json.hpp — the report writer of `packoracle pack3d voxel` (issue #11;
// keys in docs/pack3d.md), written from the typed VoxelPackResult. Numbers: exact "p/q" strings
// with `_double` companions (display only).
#pragma once
#include "packoracle/json_io.hpp"
#include "packoracle/pack3d_voxel.hpp"

namespace packoracle {

OrderedJson to_json(const VoxelPackResult& r);

}  // namespace packoracle
