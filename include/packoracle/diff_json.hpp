// packoracle/diff_json.hpp — the JSON writer of diff2d::DiffResult (issue #8, docs/diff.md).
// Number model: exact "p/q" strings, a double beside each area (display only).
#pragma once
#include "packoracle/diff2d.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle {

// {"equal", "false_free": {"region", "area", "area_double", "witness", "evidence"}, "false_blocked": {...},
//  "lost": {"edges", "points"}, "interpretation"} — the body of {"diff": ...}.
OrderedJson to_json(const diff2d::DiffResult& r, const char* evidence_key_free, const char* evidence_key_blocked);

// {"steps": [...], "summary": {...}, "exact_rule": {...}} — the body of {"diff_layout": ...}.
OrderedJson to_json(const diff2d::LayoutDiff& d);
// One line per step plus a summary (the text of `diff layout --format text`).
std::string to_text(const diff2d::LayoutDiff& d);

}  // namespace packoracle
