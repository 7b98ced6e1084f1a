// fuzz_scene_json — a scene document through read_scene_json (docs/certify3d.md; issue #13). Mesh names
// must be files of tests/fixtures/scene3d (the harness refuses other names before reading: no file
// access outside that folder). Invariants: every stone's placed mesh is its mesh under its pose
// (re-posed with the harness's own R·v + t, pose.rotation as read); a rigid pose has RᵀR = I and
// det R = 1 exactly; small scenes are certified and each pair's relation agrees with its volume.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_common.hpp"
#include "packoracle/certify3d.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/scene3d_json.hpp"

using namespace packoracle;

namespace {
const std::string kDir = PACKORACLE_FIXTURES "/scene3d";

bool allowed_name(const Json& v) {
  if (!v.is_string()) return true;  // the reader reports wrong_type
  const std::string s = v.get<std::string>();
  if (s.empty() || s.find('/') != std::string::npos || s[0] == '.') return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(kDir + "/" + s, ec);
}

bool only_fixture_meshes(const Json& doc) {
  if (!doc.is_object()) return true;
  if (doc.contains("container") && doc["container"].is_object() && doc["container"].contains("mesh") &&
      !allowed_name(doc["container"]["mesh"]))
    return false;
  if (doc.contains("stones") && doc["stones"].is_array())
    for (const Json& st : doc["stones"])
      if (st.is_object() && st.contains("mesh") && !allowed_name(st["mesh"])) return false;
  return true;
}

void check_pose(const Pose& p) {
  if (!p.rigid) return;
  const Matrix3& r = p.rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Rational d = 0;
      for (int k = 0; k < 3; ++k) d += r[k][i] * r[k][j];
      FUZZ_CHECK(d == (i == j ? 1 : 0), "rigid pose with RᵀR ≠ I");
    }
  FUZZ_CHECK(determinant(r) == 1, "rigid pose with det R ≠ 1");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) return 0;
  const NumberModel models[] = {NumberModel::decimal, NumberModel::binary64, NumberModel::binary32};
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzz::guarded([&] {
    const Json doc = parse_json_exact(text, "fuzz");
    if (!only_fixture_meshes(doc)) return;
    const Scene s = read_scene_json(doc, kDir, models[size % 3]);
    for (const SceneStone& st : s.stones) {
      check_pose(st.pose);
      FUZZ_CHECK(st.mesh_index < s.meshes.size(), "stone mesh index");
      const Mesh& m = s.meshes[st.mesh_index];
      FUZZ_CHECK(st.placed.vertices.size() == m.vertices.size(), "placed mesh vertex count");
      for (size_t v = 0; v < m.vertices.size(); ++v) {
        const Point3& a = m.vertices[v];
        const auto& R = st.pose.rotation;
        const Point3& t = st.pose.translation;
        const Point3 want{R[0][0] * a.x + R[0][1] * a.y + R[0][2] * a.z + t.x,
                          R[1][0] * a.x + R[1][1] * a.y + R[1][2] * a.z + t.y,
                          R[2][0] * a.x + R[2][1] * a.y + R[2][2] * a.z + t.z};
        FUZZ_CHECK(st.placed.vertices[v] == want, "placed vertex is not R·v + t");
      }
    }
    if (s.stones.size() > 4) return;
    const Certify3dReport r = certify3d(s);
    for (const PairResult& p : r.pairs) {
      FUZZ_CHECK(p.a < p.b && p.b < s.stones.size(), "pair indices");
      if (p.relation == PairRelation::overlap) FUZZ_CHECK(p.intersection_volume > 0 && p.witness, "overlap without volume / witness");
      if (p.relation == PairRelation::separate || p.relation == PairRelation::touching)
        FUZZ_CHECK(p.intersection_volume == 0, "non-overlapping pair with intersection volume");
    }
  });
}
