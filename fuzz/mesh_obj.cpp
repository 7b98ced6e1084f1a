// fuzz_mesh_obj — the OBJ reader (fuzz/mesh_harness.hpp; issue #13).
#include "fuzz/mesh_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz::run_mesh(data, size, "obj"); }
