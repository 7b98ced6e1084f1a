// fuzz_layout_packoracle — the packoracle layout reader (fuzz/layout_harness.hpp; issue #13).
#include "fuzz/layout_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::run_layout(data, size, packoracle::certify::InputFormat::packoracle, false);
}
