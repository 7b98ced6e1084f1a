// fuzz/mesh_harness.hpp — the mesh reader harnesses (fuzz_mesh_obj / _ply / _off / _stl_ascii /
// _stl_binary): read_mesh_text on the bytes. Invariants: face indices are in range; the mesh written
// as OFF and as OBJ (off_text / obj_text) re-reads to the same exact vertices and faces; small meshes
// are checked (check_mesh) and the report re-verified (mesh_verify.hpp).
#pragma once
#include <string>

#include "fuzz/mesh_verify.hpp"
#include "packoracle/mesh.hpp"

namespace fuzz {

inline void same_mesh(const packoracle::Mesh& a, const packoracle::Mesh& b, const char* what) {
  FUZZ_CHECK(a.vertices == b.vertices && a.faces == b.faces, what);
}

inline int run_mesh(const uint8_t* data, size_t size, const char* format) {
  using namespace packoracle;
  if (size > 262144) return 0;
  const NumberModel models[] = {NumberModel::decimal, NumberModel::binary64, NumberModel::binary32};
  const NumberModel model = models[size % 3];  // from the size: seed files are used as they are
  const std::string text(reinterpret_cast<const char*>(data), size);
  return guarded([&] {
    const Mesh m = read_mesh_text(text, format, "fuzz", model);
    for (const auto& f : m.faces)
      for (uint32_t i : f) FUZZ_CHECK(i < m.vertices.size(), "face index out of range");
    if (m.vertices.size() > 20000) return;
    same_mesh(m, read_mesh_text(off_text(m), "off", "off_text"), "OFF round trip changed the mesh");
    same_mesh(m, read_mesh_text(obj_text(m), "obj", "obj_text"), "OBJ round trip changed the mesh");
    if (m.faces.size() <= 64) verify_mesh_report(m, check_mesh(m));
  });
}

}  // namespace fuzz
