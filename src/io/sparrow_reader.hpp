// Direct reader for jagua-rs / sparrow strip-packing solutions (issue #12 goal B; docs/certify2d.md §4).
// Number model: as read_number (packoracle/json_io.hpp): every literal read from its text with
// parse_exact, then rounded by the requested NumberModel.
// It reads the solution and its instance file without building a JSON DOM, into the same Layout
// as the DOM reader (layout_formats.cpp read_jagua). It handles a subset: a solution with
// "layout" and a separate instance with "strip_height" and simple_polygon shapes, ASCII strings
// without escapes, numbers where numbers are expected. On anything else, and on any error, it
// returns nullopt and the caller reads through the DOM path, which raises every typed error
// with its location (so errors and messages are those of the DOM reader by construction).
#pragma once
#include <optional>
#include <string>

#include "packoracle/layout_formats.hpp"

namespace packoracle::certify {

// Shared with layout_formats.cpp.
void check_layout_size(const Layout& L, const std::string& where);

namespace detail {

std::string resolve_instance(const std::string& solution_path, const std::string& rel);
std::string stem_of(const std::string& path);
Container rectangle_container(const Rational& w, const Rational& h, const std::string& id);

// The layout of `solution_text` (the text of rq.layout_path), or nullopt (outside the subset or
// invalid: use the DOM reader).
std::optional<Layout> read_sparrow_direct(const ReadRequest& rq, const std::string& solution_text);

}  // namespace detail
}  // namespace packoracle::certify
