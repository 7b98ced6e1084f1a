// packoracle/input_limits.hpp — input size limits (issue #13; docs/robustness.md "Input size
// limits"). Every reader calls check_input_size before it builds what it counts, so an input that is
// too large is a typed error (input_too_large, exit 3), never a memory blow-up inside a reader.
// The limits are far above the largest real inputs (recorded in docs/robustness.md).
// Number model: none (counts).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace packoracle::limits {

struct InputLimits {
  std::uint64_t file_bytes = std::uint64_t(1) << 30;  // 1 GiB per input file (also standard input)
  std::uint64_t shape_vertices = 1000000;             // per 2D shape, outer ring and holes together
  std::uint64_t layout_items = 1000000;               // per layout: item types, and placements
  std::uint64_t mesh_faces = 10000000;                // per mesh (after triangulating polygons)
  std::uint64_t mesh_vertices = 10000000;             // per mesh
};

enum class InputCount { file_bytes, shape_vertices, layout_items, mesh_faces, mesh_vertices };

// The limits in force (defaults above); set_input_limits is for library users and tests (set them
// before any reader runs: they are not synchronised).
const InputLimits& input_limits();
void set_input_limits(const InputLimits& l);

// Throws Error(input_too_large) naming `where`, the count and the limit when count > the limit.
void check_input_size(InputCount what, std::uint64_t count, const std::string& where);

// Vertices of a shape: the outer ring and every hole.
template <class Ring>
std::uint64_t shape_vertex_count(const Ring& outer, const std::vector<Ring>& holes) {
  std::uint64_t n = outer.size();
  for (const Ring& h : holes) n += h.size();
  return n;
}

}  // namespace packoracle::limits
