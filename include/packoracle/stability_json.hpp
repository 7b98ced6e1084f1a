// packoracle/stability_json.hpp — JSON writer of the stability verdict (issue #10; docs/stability.md),
// written from the typed StabilityReport (src/io/stability_json.cpp). Numbers: exact "p/q".
#pragma once
#include "packoracle/json_io.hpp"
#include "packoracle/settle_json.hpp"
#include "packoracle/stability3d.hpp"

namespace packoracle {

OrderedJson to_json(const StabilityReport& r, const Scene& scene, const StabilityOptions& options);

}  // namespace packoracle
