// Scene JSON reader and exact poses (issue #4 part B; docs/certify3d.md §scene).
#include <catch2/catch.hpp>

#include "packoracle/certify3d_json.hpp"
#include "packoracle/scene3d_json.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/scene3d.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {
Scene scene_from(const std::string& text, NumberModel model = NumberModel::decimal) {
  return read_scene_json(parse_json_exact(text, "test"), fixture("scene3d"), model);
}
ErrorCode code_of(const std::string& text) {
  try {
    scene_from(text);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::internal;
}
}  // namespace

TEST_CASE("scene: quaternion gives the exact rotation M(q)/|q|^2", "[scene3d]") {
  const Matrix3 r = quaternion_to_matrix(Q("1"), Q("1"), Q("1"), Q("0"));  // |q|² = 3, not a square
  const char* want[3][3] = {{"1/3", "2/3", "2/3"}, {"2/3", "1/3", "-2/3"}, {"-2/3", "2/3", "-1/3"}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) CHECK(to_string(r[i][j]) == want[i][j]);
  Pose p;
  p.kind = Pose::Kind::quaternion;
  p.rotation = r;
  p.translation = {0, 0, 0};
  assess_rigidity(p);
  CHECK(p.rigid);
  CHECK(p.orthonormality_deviation == 0);
  CHECK(p.det_minus_one == 0);
  // A non-unit rational quaternion with |q|² = 15 is normalised exactly too.
  Pose p2;
  p2.rotation = quaternion_to_matrix(Q("3"), Q("1"), Q("2"), Q("1"));
  assess_rigidity(p2);
  CHECK(p2.rigid);
  CHECK_THROWS_AS(quaternion_to_matrix(Q("0"), Q("0"), Q("0"), Q("0")), Error);
}

TEST_CASE("scene: reads box container, stones, poses; loads each mesh file once", "[scene3d]") {
  const Scene s = read_scene(fixture("scene3d/stack.json"));
  CHECK(s.container_kind == Scene::ContainerKind::box);
  CHECK(to_string(s.box.max.z) == "4");
  REQUIRE(s.stones.size() == 4);
  CHECK(s.meshes.size() == 1);  // four stones, one file
  CHECK(s.stones[1].id == "top");
  CHECK(to_string(s.stones[1].pose.translation.z) == "5/2");  // 2.5 read exactly
  CHECK(to_string(bounding_box(s.stones[1].placed).min.z) == "5/2");
  CHECK(s.stones[0].pose.rigid);
}

TEST_CASE("scene: rotated stone keeps its exact volume", "[scene3d]") {
  const Scene s = read_scene(fixture("scene3d/quaternion.json"));
  REQUIRE(s.stones.size() == 1);
  CHECK(s.stones[0].pose.rigid);
  CHECK(to_string(mesh_volume(s.stones[0].placed)) == "1");
  const Box3 b = bounding_box(s.stones[0].placed);
  CHECK(to_string(b.min.z) == "0");
  CHECK(to_string(b.max.z) == "5/3");
  CHECK(to_string(b.min.y) == "-2/3");
}

TEST_CASE("scene: a float-printed matrix is applied as given and reported not_rigid", "[scene3d]") {
  const Scene s = read_scene(fixture("scene3d/not_rigid.json"));
  const Pose& p = s.stones[0].pose;
  CHECK_FALSE(p.rigid);
  const Rational c = Q("0.8660254");
  const Rational dev = Q("3/4") - c * c;  // (RᵀR)_00 − 1 = c² + 1/4 − 1; off-diagonals are exactly 0
  CHECK(p.orthonormality_deviation == dev);
  CHECK(to_string(p.orthonormality_deviation) == "163871/25000000000000");
  CHECK(to_string(p.det_minus_one) == "-163871/25000000000000");
  CHECK(p.det_minus_one == -dev);
  CHECK(mesh_volume(s.stones[0].placed) == c * c + Q("1/4"));  // det × 1, never "fixed"
  CHECK(s.stones[0].placed.vertices[4].x == c);                // vertex (1,0,0) ↦ (c, 1/2, 0)
}

TEST_CASE("scene: typed errors", "[scene3d]") {
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}}, "stones": [], "extra": 1})") ==
        ErrorCode::unknown_key);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "cube.off", "pose": {"translation": [0,0,0], "scale": 2}}]})") ==
        ErrorCode::unknown_key);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}}, "stones": [{"id": "a"}]})") ==
        ErrorCode::missing_key);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "no_such.off"}]})") == ErrorCode::io_error);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "cube.off", "pose": {"translation": ["nan",0,0]}}]})") == ErrorCode::bad_number);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [0,1,1]}}, "stones": []})") ==
        ErrorCode::invalid_argument);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "cube.off"}, {"id": "a", "mesh": "cube.off"}]})") == ErrorCode::invalid_argument);
  CHECK(code_of(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "cube.off", "pose": {"quaternion": [0,0,0,0]}}]})") == ErrorCode::invalid_argument);
  try {
    scene_from(R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
      "stones": [{"id": "a", "mesh": "cube.off"}, {"id": "b", "mesh": "cube.off", "pose": {"matrix": [[1,0],[0,1]]}}]})");
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::wrong_type);
    CHECK(e.item() == 1L);
  }
}

TEST_CASE("scene: --numbers binary32 reinterprets pose numbers", "[scene3d]") {
  const std::string doc = R"({"container": {"box": {"min": [0,0,0], "max": [1,1,1]}},
    "stones": [{"id": "a", "mesh": "cube.off", "pose": {"translation": [0.1, 0, 0]}}]})";
  CHECK(to_string(scene_from(doc).stones[0].pose.translation.x) == "1/10");
  CHECK(to_string(scene_from(doc, NumberModel::binary32).stones[0].pose.translation.x) == "13421773/134217728");
}

// Issue #14: one pose reader for scenes and heightmap-check --pose; det R ≤ 0 is rejected.
TEST_CASE("pose: one reader; a reflection or collapse is invalid_argument, a quaternion is exact", "[scene3d]") {
  auto pose_of = [](const char* text) { return read_pose(parse_json_exact(text, "pose"), NumberModel::decimal, "pose"); };
  auto pose_error = [&](const char* text) {
    try {
      pose_of(text);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::internal;
  };
  CHECK(pose_error(R"({"matrix": [[-1,0,0],[0,1,0],[0,0,1]]})") == ErrorCode::invalid_argument);  // det −1
  CHECK(pose_error(R"({"matrix": [[0,1,0],[1,0,0],[0,0,1]]})") == ErrorCode::invalid_argument);   // swap: det −1
  CHECK(pose_error(R"({"matrix": [[1,0,0],[0,1,0],[0,0,0]]})") == ErrorCode::invalid_argument);   // det 0
  CHECK(pose_error(R"({"quaternion": [0,0,0,0]})") == ErrorCode::invalid_argument);
  CHECK(pose_error(R"({"matrix": [[1,0,0],[0,1,0],[0,0,1]], "scale": 2})") == ErrorCode::unknown_key);
  // a float-printed rotation (det > 0) is accepted and flagged, never repaired
  const Pose f = pose_of(R"({"matrix": [[1,0,0],[0,1,0],[0,0,1.01]]})");
  CHECK_FALSE(f.rigid);
  CHECK(to_string(f.det_minus_one) == "1/100");
  // q = [1,1,1,0]: hand-computed R = [[1,2,2],[2,1,−2],[−2,2,−1]]/3, translation exact
  const Pose p = pose_of(R"({"quaternion": [1,1,1,0], "translation": [0.1, 0, "1/3"]})");
  CHECK(p.rigid);
  CHECK(to_string(p.rotation[1][2]) == "-2/3");
  CHECK(to_string(p.rotation[2][0]) == "-2/3");
  CHECK(to_string(p.translation.x) == "1/10");
  // the scene reader rejects the reflection the same way, naming the stone
  try {
    read_scene(fixture("scene3d/reflection.json"));
    FAIL("reflection accepted");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::invalid_argument);
    CHECK(e.item() == std::optional<long>(0));
  }
}
