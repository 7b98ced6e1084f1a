// The packer orientation set (orientations3d.hpp, issue #11): checked against hand facts of the cube
// group — 24 distinct rotations, each RᵀR = I and det R = +1 computed here, and a cube corner's images.
#include <catch2/catch.hpp>

#include <set>

#include "packoracle/error.hpp"
#include "packoracle/orientations3d.hpp"

using namespace packoracle;

namespace {
Rational det3(const Matrix3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
bool orthonormal(const Matrix3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Rational s = 0;
      for (int k = 0; k < 3; ++k) s += m[k][i] * m[k][j];
      if (s != (i == j ? 1 : 0)) return false;
    }
  return true;
}
std::string key(const Point3& p) { return p.x.get_str() + "," + p.y.get_str() + "," + p.z.get_str(); }
}  // namespace

TEST_CASE("packer_orientations: identity, z quarter turns, the 24 cube rotations", "[orientations3d]") {
  CHECK(packer_orientations(AxisTurns::identity, {}).size() == 1);
  const auto z = packer_orientations(AxisTurns::z, {});
  REQUIRE(z.size() == 4);
  // (1,0,0) under k quarter turns about z: (1,0,0), (0,1,0), (-1,0,0), (0,-1,0) in that order.
  const char* images[4] = {"1,0,0", "0,1,0", "-1,0,0", "0,-1,0"};
  for (int k = 0; k < 4; ++k) CHECK(key(apply(z[k], Point3{1, 0, 0})) == images[k]);

  const auto all = packer_orientations(AxisTurns::all, {});
  REQUIRE(all.size() == 24);
  CHECK(all[0].kind == Pose::Kind::identity);
  std::set<std::string> corner_images;  // the corner (1,2,3) has 24 distinct images under the group
  for (const Pose& p : all) {
    CHECK(orthonormal(p.rotation));
    CHECK(det3(p.rotation) == 1);
    CHECK(p.rigid);
    corner_images.insert(key(apply(p, Point3{1, 2, 3})));
  }
  CHECK(corner_images.size() == 24);
}

TEST_CASE("packer_orientations: user quaternions exact, duplicates dropped, q = 0 refused", "[orientations3d]") {
  // q = (1, 0, 0, 1): 90° about z, unnormalised; already among the z turns, so not repeated.
  CHECK(packer_orientations(AxisTurns::z, {{Rational(1), Rational(0), Rational(0), Rational(1)}}).size() == 4);
  // q = (2, 0, 0, 1): rotation about z with cos θ = (4−1)/5 = 3/5, sin θ = 2·2·1/5 = 4/5.
  const auto o = packer_orientations(AxisTurns::identity, {{Rational(2), Rational(0), Rational(0), Rational(1)}});
  REQUIRE(o.size() == 2);
  CHECK(o[1].kind == Pose::Kind::quaternion);
  CHECK(key(apply(o[1], Point3{1, 0, 0})) == "3/5,4/5,0");
  CHECK(o[1].rigid);
  CHECK_THROWS_AS(packer_orientations(AxisTurns::identity, {{Rational(0), Rational(0), Rational(0), Rational(0)}}), Error);
}
