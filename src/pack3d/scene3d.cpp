// Exact poses (issue #4, docs/certify3d.md §scene). The scene / pose readers are in
// src/io/3d/scene3d_json.cpp (issue #9).
#include "packoracle/scene3d.hpp"

#include "packoracle/error.hpp"

namespace packoracle {

void assess_rigidity(Pose& pose) {
  const Matrix3& r = pose.rotation;
  Rational dev = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Rational g = r[0][i] * r[0][j] + r[1][i] * r[1][j] + r[2][i] * r[2][j];  // (RᵀR)_ij
      if (i == j) g -= 1;
      Rational a = abs(g);
      if (a > dev) dev = a;
    }
  const Rational det = determinant(r);
  pose.orthonormality_deviation = dev;
  pose.det_minus_one = det - 1;
  pose.rigid = dev == 0 && det == 1;
}

Point3 apply(const Pose& pose, const Point3& v) {
  const Matrix3& r = pose.rotation;
  return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z + pose.translation.x,
          r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z + pose.translation.y,
          r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z + pose.translation.z};
}

Mesh posed(const Mesh& m, const Pose& pose) {
  Mesh out;
  out.faces = m.faces;
  out.vertices.reserve(m.vertices.size());
  if (pose.kind == Pose::Kind::identity) {
    for (const Point3& v : m.vertices)
      out.vertices.push_back({v.x + pose.translation.x, v.y + pose.translation.y, v.z + pose.translation.z});
  } else {
    for (const Point3& v : m.vertices) out.vertices.push_back(apply(pose, v));
  }
  return out;
}

}  // namespace packoracle
