// packoracle/diff3d_json.hpp — JSON writer of the typed Diff3dReport (issue #10; keys in
// docs/stability.md §diff3d). Numbers: exact "p/q" strings with `_double` companions (display only).
#pragma once
#include "packoracle/diff3d.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle {

// `packoracle diff3d` output; `peer` / `reference` give the stone ids as written (numbers stay numbers).
OrderedJson to_json(const Diff3dReport& r, const Scene& peer, const Scene* reference);

}  // namespace packoracle
