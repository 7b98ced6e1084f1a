// packoracle/certify3d_json.hpp — writers of the typed Certify3dReport (issue #9; keys in
// docs/certify3d.md). The kernel (src/pack3d/certify3d.cpp) builds the report; these only format it.
// Number model: exact rationals as "p/q" strings with `_double` companions (display only).
#pragma once
#include <string>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_json.hpp"

namespace packoracle {

// The output document of `packoracle certify3d` (key order is part of the contract).
OrderedJson to_json(const Certify3dReport& r);
// The certify3d summary the 3D packers embed in their reports (docs/pack3d.md): verdict, feasible,
// counts, overlaps with exact volumes, outside stones, used height, volume sum, ρ_honest, ρ_bbox.
OrderedJson certify3d_summary_json(const Certify3dReport& r);
// The `--format text` summary.
std::string to_text(const Certify3dReport& r);

// 0.1 signatures (the report now carries everything; `scene` is not read).
inline OrderedJson to_json(const Certify3dReport& r, const Scene&) { return to_json(r); }
inline std::string to_text(const Certify3dReport& r, const Scene&) { return to_text(r); }

}  // namespace packoracle
