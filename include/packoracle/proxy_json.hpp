// packoracle/proxy_json.hpp — writers of the typed ProxyReport (issue #9; keys in docs/geom3d.md).
// Number model: exact rationals as "p/q" strings, `_double` companions for display.
#pragma once
#include <string>
#include <vector>

#include "packoracle/mesh_json.hpp"
#include "packoracle/proxy_check.hpp"

namespace packoracle {

// {"mesh_volume", "union_volume", "missed_volume", "false_volume", "all_convex", "pieces": [...]}
OrderedJson to_json(const ProxyReport& r);
// The document of `packoracle proxy-check MESH --pieces ...`: {"verdict", "file", "numbers"} +
// to_json(r), each piece with its "file" (piece_files[i]; size must equal r.pieces.size()).
OrderedJson proxy_check_document(const ProxyReport& r, const std::string& file,
                                 const std::vector<std::string>& piece_files, NumberModel numbers);

}  // namespace packoracle
