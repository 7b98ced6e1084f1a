// packoracle/settle3d_json.hpp — writers of the settle report and the settled scene document
// (issue #10; docs/stability.md). Kept out of settle3d.hpp: kernel headers do not include JSON.
// Number model: exact rationals as "p/q" strings (doubles beside them are display only).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/mesh_json.hpp"
#include "packoracle/settle3d.hpp"

namespace packoracle {

// The scene document (docs/certify3d.md format) of `scene` with its current exact poses; mesh paths
// are written relative to `out_dir` (the folder of the document; "" = as written in the input).
OrderedJson scene_document(const Scene& scene, const std::optional<std::string>& out_dir = std::nullopt);
// `packoracle settle` report (docs/stability.md §settle output).
OrderedJson to_json(const SettleReport& r, const Scene& scene);
OrderedJson contacts_json(const std::vector<Contact>& contacts, const Scene& scene);

}  // namespace packoracle
