// The orientation set of the 3D reference packers (issue #11, §2.1); see orientations3d.hpp.
#include "packoracle/orientations3d.hpp"

#include <algorithm>

#include "packoracle/error.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {
namespace {

Matrix3 identity_matrix() {
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = i == j ? 1 : 0;
  return r;
}

// Quarter turn k·90° about z: (x, y) ↦ (x cos − y sin, x sin + y cos).
Matrix3 z_turn(int k) {
  static const int c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
  Matrix3 r = identity_matrix();
  r[0][0] = c[k]; r[0][1] = -s[k];
  r[1][0] = s[k]; r[1][1] = c[k];
  return r;
}

// The 24 signed permutation matrices with det +1, in lexicographic order of their 9 entries (after
// the identity, which callers put first).
std::vector<Matrix3> cube_rotations() {
  std::vector<std::array<int, 9>> found;
  int perm[3] = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      std::array<int, 9> m{};
      for (int i = 0; i < 3; ++i) m[3 * i + perm[i]] = (signs >> i & 1) ? -1 : 1;
      const int det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                      m[2] * (m[3] * m[7] - m[4] * m[6]);
      if (det == 1) found.push_back(m);
    }
  } while (std::next_permutation(perm, perm + 3));
  std::sort(found.begin(), found.end());
  std::vector<Matrix3> out;
  for (const auto& m : found) {
    Matrix3 r;
    for (int i = 0; i < 9; ++i) r[i / 3][i % 3] = m[i];
    out.push_back(r);
  }
  return out;
}

Pose matrix_pose(const Matrix3& r, Pose::Kind kind) {
  Pose p;
  p.kind = kind;
  p.rotation = r;
  p.translation = Point3{0, 0, 0};
  assess_rigidity(p);
  return p;
}

}  // namespace

std::vector<Pose> packer_orientations(AxisTurns turns, const std::vector<std::array<Rational, 4>>& user_quaternions) {
  std::vector<Matrix3> axis;
  const Matrix3 id = identity_matrix();
  axis.push_back(id);
  if (turns == AxisTurns::z)
    for (int k = 1; k < 4; ++k) axis.push_back(z_turn(k));
  if (turns == AxisTurns::all)
    for (const Matrix3& r : cube_rotations())
      if (r != id) axis.push_back(r);

  std::vector<Pose> out;
  auto seen = [&](const Matrix3& r) {
    return std::any_of(out.begin(), out.end(), [&](const Pose& p) { return p.rotation == r; });
  };
  for (std::size_t i = 0; i < axis.size(); ++i)
    if (!seen(axis[i])) out.push_back(matrix_pose(axis[i], i == 0 ? Pose::Kind::identity : Pose::Kind::matrix));
  for (std::size_t i = 0; i < user_quaternions.size(); ++i) {
    const auto& q = user_quaternions[i];
    if (q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0)
      throw Error(ErrorCode::invalid_argument, "orientation quaternion " + std::to_string(i) + " is 0");
    const Matrix3 r = quaternion_to_matrix(q[0], q[1], q[2], q[3]);
    if (seen(r)) continue;
    Pose p = matrix_pose(r, Pose::Kind::quaternion);
    p.quaternion = q;
    out.push_back(p);
  }
  return out;
}

}  // namespace packoracle
