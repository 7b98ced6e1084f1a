// fuzz_mesh_stl_binary — the binary STL reader (fuzz/mesh_harness.hpp; issue #13): the input is cut
// to 84 + 50·n bytes and, unless the first header byte is odd, its count field is set to n, so the
// size rule selects the binary reader (an odd first byte keeps the given count: mismatch paths).
#include <vector>

#include "fuzz/mesh_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 84) return 0;
  const size_t n = (size - 84) / 50;
  std::vector<uint8_t> b(data, data + 84 + 50 * n);
  if (!(b[0] & 1))
    for (int k = 0; k < 4; ++k) b[80 + k] = static_cast<uint8_t>(n >> (8 * k));
  return fuzz::run_mesh(b.data(), b.size(), "stl");
}
