#include "packoracle/error.hpp"

#include <algorithm>

namespace packoracle {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::io_error: return "io_error";
    case ErrorCode::json_syntax: return "json_syntax";
    case ErrorCode::unknown_key: return "unknown_key";
    case ErrorCode::missing_key: return "missing_key";
    case ErrorCode::wrong_type: return "wrong_type";
    case ErrorCode::bad_number: return "bad_number";
    case ErrorCode::number_too_large: return "number_too_large";
    case ErrorCode::too_few_vertices: return "too_few_vertices";
    case ErrorCode::zero_area: return "zero_area";
    case ErrorCode::self_intersection: return "self_intersection";
    case ErrorCode::hole_outside: return "hole_outside";
    case ErrorCode::hole_crossing: return "hole_crossing";
    case ErrorCode::mesh_syntax: return "mesh_syntax";
    case ErrorCode::mesh_open: return "mesh_open";
    case ErrorCode::mesh_non_manifold: return "mesh_non_manifold";
    case ErrorCode::mesh_inconsistent_orientation: return "mesh_inconsistent_orientation";
    case ErrorCode::mesh_inward_orientation: return "mesh_inward_orientation";
    case ErrorCode::mesh_self_intersection: return "mesh_self_intersection";
    case ErrorCode::mesh_degenerate_face: return "mesh_degenerate_face";
    case ErrorCode::mesh_multiple_components: return "mesh_multiple_components";
    case ErrorCode::mesh_genus: return "mesh_genus";
    case ErrorCode::mesh_unused_vertices: return "mesh_unused_vertices";
    case ErrorCode::invalid_argument: return "invalid_argument";
    case ErrorCode::input_too_large: return "input_too_large";
    case ErrorCode::resource_limit: return "resource_limit";
    case ErrorCode::internal: return "internal";
  }
  return "internal";
}

ExitCode exit_code_for(ErrorCode code) {
  switch (code) {
    case ErrorCode::resource_limit: return ExitCode::undecided;
    case ErrorCode::internal: return ExitCode::internal;
    default: return ExitCode::invalid_input;
  }
}

// Length of the valid UTF-8 sequence starting at s[i] (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF), or 0 if s[i] does not start one.
static size_t utf8_sequence_length(std::string_view s, size_t i) {
  const auto at = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = at(i);
  if (c < 0x80) return 1;
  size_t n;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > s.size()) return 0;
  if (at(i + 1) < lo || at(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (at(i + k) < 0x80 || at(i + k) > 0xBF) return 0;
  return n;
}

bool is_valid_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const size_t n = utf8_sequence_length(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

static std::string escape_bytes(std::string_view s, bool controls) {
  static const char* hex = "0123456789ABCDEF";
  auto is_control = [](unsigned char c) { return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f; };
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const size_t n = utf8_sequence_length(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    // C1 controls U+0080..U+009F are the two bytes C2 80..C2 9F.
    const bool c1 = n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) <= 0x9F;
    if (n == 0 || (controls && ((n == 1 && is_control(c)) || c1))) {
      for (size_t k = 0; k < std::max<size_t>(n, 1); ++k) {
        const auto b = static_cast<unsigned char>(s[i++]);
        out += "\\x";
        out += hex[b >> 4];
        out += hex[b & 15];
      }
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string escape_invalid_utf8(std::string_view s) { return escape_bytes(s, false); }
std::string escape_for_display(std::string_view s) { return escape_bytes(s, true); }

static std::string render(ErrorCode code, const std::string& message, std::optional<long> item,
                          std::optional<long> vertex) {
  std::string s = std::string(to_string(code));
  if (item) s += " (item " + std::to_string(*item) + (vertex ? ", vertex " + std::to_string(*vertex) : "") + ")";
  else if (vertex) s += " (vertex " + std::to_string(*vertex) + ")";
  return s + ": " + message;
}

Error::Error(ErrorCode code, std::string message, std::optional<long> item, std::optional<long> vertex)
    : std::runtime_error(render(code, escape_invalid_utf8(message), item, vertex)),
      code_(code), message_(escape_invalid_utf8(message)), item_(item), vertex_(vertex) {}

Error Error::with_item(long item) const {
  return item_ ? *this : Error(code_, message_, item, vertex_);
}

}  // namespace packoracle
