// packoracle/orientations3d.hpp — the deterministic orientation set of the 3D reference packers
// (issue #11, §2.1 "per orientation o"). Number model: exact rationals. Every rotation is exactly
// orthonormal with det +1: the axis-aligned turns are signed permutation matrices, a user rotation is a
// rational quaternion q with R = M(q)/|q|² (quaternion_to_matrix, no square root).
#pragma once
#include <array>
#include <vector>

#include "packoracle/scene3d.hpp"

namespace packoracle {

enum class AxisTurns {
  identity,  // the identity only
  z,         // the 4 quarter turns about z (0°, 90°, 180°, 270°), footprint-changing only
  all        // the 24 rotations of the cube (every axis-aligned orientation)
};

// The orientation set in a fixed order: the axis turns (identity first; "all" in lexicographic order
// of the matrix entries), then each user quaternion [w, x, y, z] in the order given (q = 0 is an
// invalid_argument Error). A rotation already in the list is not repeated. Axis turns have kind
// identity (the first) or matrix (a signed permutation matrix), user rotations kind quaternion; every
// pose is rigid (assessed exactly) with translation 0.
std::vector<Pose> packer_orientations(AxisTurns turns, const std::vector<std::array<Rational, 4>>& user_quaternions);

}  // namespace packoracle
