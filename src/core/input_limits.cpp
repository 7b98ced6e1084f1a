// Input size limits (issue #13): the one check every reader calls.
#include "packoracle/input_limits.hpp"

#include "packoracle/error.hpp"

namespace packoracle::limits {

namespace {
InputLimits g_limits;

std::uint64_t limit_of(const InputLimits& l, InputCount w) {
  switch (w) {
    case InputCount::file_bytes: return l.file_bytes;
    case InputCount::shape_vertices: return l.shape_vertices;
    case InputCount::layout_items: return l.layout_items;
    case InputCount::mesh_faces: return l.mesh_faces;
    case InputCount::mesh_vertices: return l.mesh_vertices;
  }
  return 0;
}

const char* noun(InputCount w) {
  switch (w) {
    case InputCount::file_bytes: return "bytes";
    case InputCount::shape_vertices: return "vertices in one shape";
    case InputCount::layout_items: return "items in one layout";
    case InputCount::mesh_faces: return "faces in one mesh";
    case InputCount::mesh_vertices: return "vertices in one mesh";
  }
  return "?";
}
}  // namespace

const InputLimits& input_limits() { return g_limits; }

void set_input_limits(const InputLimits& l) {
  g_limits = l;
}

void check_input_size(InputCount what, std::uint64_t count, const std::string& where) {
  const std::uint64_t lim = limit_of(g_limits, what);
  if (count <= lim) return;
  throw Error(ErrorCode::input_too_large, where + ": " + std::to_string(count) + " " + noun(what) + ", more than the limit of " +
                                              std::to_string(lim) + " (docs/robustness.md, \"Input size limits\")");
}

}  // namespace packoracle::limits
