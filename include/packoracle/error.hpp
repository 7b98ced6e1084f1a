// packoracle/error.hpp — the typed error used by every layer (design card: "bad input gets a
// clear typed error naming the item and vertex, exit code 3").
// Number model: none (messages only).
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace packoracle {

// Process exit codes (issue #2): 0 ok, 1 negative answer, 2 usage, 3 invalid input,
// 4 undecided, 70 internal.
enum class ExitCode : int { ok = 0, negative = 1, usage = 2, invalid_input = 3, undecided = 4, internal = 70 };

enum class ErrorCode {
  // input documents
  io_error,          // file cannot be read or written
  json_syntax,       // not JSON
  unknown_key,       // a key the schema does not define
  missing_key,
  wrong_type,        // e.g. a string where an array is expected
  bad_number,        // "nan", "1e", "0x10", "1/0" ...
  number_too_large,  // |x| > 10^15 or a numerator/denominator over the bit limit
  // 2D shapes (§1.1)
  too_few_vertices,  // fewer than 3 distinct vertices
  zero_area,
  self_intersection,
  hole_outside,      // a hole not inside the outer ring
  hole_crossing,     // a hole touching or crossing the outer ring or another hole
  // 3D meshes (§2, issue #4)
  mesh_syntax,
  mesh_open,
  mesh_non_manifold,
  mesh_inconsistent_orientation,
  mesh_inward_orientation,
  mesh_self_intersection,
  mesh_degenerate_face,
  mesh_multiple_components,
  mesh_genus,
  mesh_unused_vertices,
  // everything else
  invalid_argument,  // well-formed input that the command cannot accept (e.g. unknown format)
  input_too_large,   // over an input size limit (packoracle/input_limits.hpp, issue #13): exit 3
  resource_limit,    // a time / bit-size limit was hit: the answer is undecided
  internal,
};

const char* to_string(ErrorCode code);
ExitCode exit_code_for(ErrorCode code);

// Input bytes that are not UTF-8 (issue #14 item 6): JSON output cannot hold them.
bool is_valid_utf8(std::string_view s);
// s with every byte that is not part of a valid UTF-8 sequence written as the text "\xNN".
std::string escape_invalid_utf8(std::string_view s);
// For text a person reads (documents, SVG, stderr): as escape_invalid_utf8, and also every C0 control
// byte except TAB, LF, CR, and DEL written as "\xNN", so no input can drive a terminal or break XML.
std::string escape_for_display(std::string_view s);

// The message is stored with escape_invalid_utf8 applied, so it can always be written as JSON.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, std::string message, std::optional<long> item = std::nullopt,
        std::optional<long> vertex = std::nullopt);
  ErrorCode code() const noexcept { return code_; }
  const std::string& message() const noexcept { return message_; }
  std::optional<long> item() const noexcept { return item_; }
  std::optional<long> vertex() const noexcept { return vertex_; }
  // Returns a copy naming `item` (kept if the error already names one).
  Error with_item(long item) const;

 private:
  ErrorCode code_;
  std::string message_;
  std::optional<long> item_, vertex_;
};

}  // namespace packoracle
