#include "packoracle/error.hpp"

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

static std::string render(ErrorCode code, const std::string& message, std::optional<long> item,
                          std::optional<long> vertex) {
  std::string s = std::string(to_string(code));
  if (item) s += " (item " + std::to_string(*item) + (vertex ? ", vertex " + std::to_string(*vertex) : "") + ")";
  else if (vertex) s += " (vertex " + std::to_string(*vertex) + ")";
  return s + ": " + message;
}

Error::Error(ErrorCode code, std::string message, std::optional<long> item, std::optional<long> vertex)
    : std::runtime_error(render(code, message, item, vertex)),
      code_(code), message_(std::move(message)), item_(item), vertex_(vertex) {}

Error Error::with_item(long item) const {
  return item_ ? *this : Error(code_, message_, item, vertex_);
}

}  // namespace packoracle
