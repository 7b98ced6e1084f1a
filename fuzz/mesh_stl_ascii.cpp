// fuzz_mesh_stl_ascii — the ASCII STL reader (fuzz/mesh_harness.hpp; issue #13). An input that the
// size rule would read as binary STL (84 + 50·n bytes with n in its header) loses its last byte.
#include "fuzz/mesh_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size >= 84) {
    uint64_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | data[80 + k];
    if (84 + 50 * n == size) --size;
  }
  return fuzz::run_mesh(data, size, "stl");
}
