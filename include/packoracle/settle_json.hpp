// packoracle/settle_json.hpp — JSON writers of the settle results (issue #10; docs/stability.md),
// written from the typed values of settle3d.hpp (src/io/settle_json.cpp). Numbers: exact "p/q".
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/json_io.hpp"
#include "packoracle/settle3d.hpp"

namespace packoracle {

// The scene document (docs/certify3d.md format) of `scene` with its current exact poses; mesh paths
// are written relative to `out_dir` (the folder of the document; "" = as written in the input).
OrderedJson scene_document(const Scene& scene, const std::optional<std::string>& out_dir = std::nullopt);
// `packoracle settle` report (docs/stability.md §settle output).
OrderedJson to_json(const SettleReport& r, const Scene& scene);
OrderedJson contacts_json(const std::vector<Contact>& contacts, const Scene& scene);

}  // namespace packoracle
