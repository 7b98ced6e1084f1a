// packoracle/layout_formats.hpp — readers for the three layout formats `certify` accepts
// (issue #3, docs/certify2d.md §1): packoracle's own layout JSON, jagua-rs / sparrow instance +
// solution (SPP and BPP), and the Frahan fixtures with `claimed_layouts`.
// Number model: every number (coordinates, translations, angles, strip sizes) is read from its
// text and then rounded by the requested NumberModel (decimal = exact text, binary64, binary32).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/certify2d.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::certify {

enum class InputFormat { automatic, packoracle, jagua, frahan };
InputFormat parse_input_format(const std::string& name);  // auto|packoracle|jagua|frahan

struct ReadRequest {
  std::string layout_path;                  // "-" = stdin
  std::optional<std::string> instance_path;  // jagua: overrides the solution's "instance" key
  std::optional<std::string> layout_name;    // frahan: one claimed layout
  InputFormat format = InputFormat::automatic;
  NumberModel numbers = NumberModel::decimal;
};

// One layout, or (Frahan without layout_name) every claimed layout in name order.
// Throws packoracle::Error (exit 3) for unreadable or invalid input.
std::vector<Layout> read_layouts(const ReadRequest& request);

// Same, from an already parsed document (`request.layout_path` names it in messages and is the
// base for a jagua solution's relative "instance" path).
std::vector<Layout> read_layouts(const Json& doc, const ReadRequest& request);

// The format detected for a parsed document (never `automatic`); throws invalid_argument.
InputFormat detect_format(const Json& doc);

}  // namespace packoracle::certify
