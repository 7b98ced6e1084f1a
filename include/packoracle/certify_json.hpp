// packoracle/certify_json.hpp — writers of the 2D certifier's typed Report (issue #9 "typed
// results first"; schema in docs/certify2d.md §6). The kernel (src/certify2d) builds the Report;
// these functions only format it.
// Number model: exact rationals are written as "p/q" strings, each with a `_double` companion
// where the schema has one (to_double: nearest double, display only); enclosures as
// {lower, upper, lower_double, upper_double}.
#pragma once
#include <string>

#include "packoracle/certify2d.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::certify {

// The documented JSON object of one certification (key order is part of the contract).
OrderedJson to_json(const Report& report);

// The `--format text` summary of one certification.
std::string text_summary(const Report& report);

}  // namespace packoracle::certify
