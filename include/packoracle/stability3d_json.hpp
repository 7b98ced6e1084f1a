// packoracle/stability3d_json.hpp — writer of the stability report (issue #10; docs/stability.md).
// Kept out of stability3d.hpp: kernel headers do not include JSON.
// Number model: exact rationals as "p/q" strings (doubles beside them are display only).
#pragma once
#include "packoracle/settle3d_json.hpp"
#include "packoracle/stability3d.hpp"

namespace packoracle {

OrderedJson to_json(const StabilityReport& r, const Scene& scene, const StabilityOptions& options);

}  // namespace packoracle
