// packoracle/pack3d_heightmap.hpp — the seed's per-column interval heightmap packer, run exactly
// (issue #11 §2.1; docs/pack3d.md "pack3d heightmap"). Number model: exact rationals everywhere
// (pitch, weights, profiles, heights, scores, poses); the only non-exact inputs are the seed (an
// integer) and the wall-clock time limit. Writers: packoracle/pack3d_heightmap_json.hpp.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "packoracle/orientations3d.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle {

enum class ProfileModel {
  exact,   // B°(m), T°(m) = true min / max z of the stone over each closed cell (never interpenetrates)
  sampled  // the seed's samples (vertices, centroids, cell centres): may interpenetrate
};
enum class PackOrder { input, volume };  // volume: largest exact volume first (ties: input order)
const char* to_string(ProfileModel m);
const char* to_string(PackOrder o);

struct HeightmapPackOptions {
  Rational pitch;                                  // h > 0 (required)
  AxisTurns turns = AxisTurns::identity;
  std::vector<std::array<Rational, 4>> quaternions;  // user rotations (packer_orientations)
  Rational w_h = 1;                                // weight of the raised height Σ max(0, z + T° − H)
  Rational w_c = Rational(1, 100);                 // weight of the corner term a_x + a_y (cells)
  std::size_t max_candidates = 0;                  // feasible candidates scored per stone; 0 = all
  std::uint64_t seed = 1;                          // tie-break among equal scores (printed)
  ProfileModel profile = ProfileModel::exact;
  PackOrder order = PackOrder::volume;
  double time_limit = 0;                           // seconds, 0 = none: past it, undecided
};

struct HeightmapPlacement {
  std::size_t stone = 0;        // index into the input scene's stones
  std::size_t orientation = 0;  // index into HeightmapPackResult::orientations
  long ax = 0, ay = 0;          // anchor cell: the stone's rotated bbox min x,y at (x0 + ax h, y0 + ay h)
  Rational z;                   // rest height = translation z of the rotated stone
  Rational score;               // S(a, o)
  bool in_void = false;         // z below max_m [H(a+m) − B°(m)]: placed in a void under an overhang
  std::size_t candidates = 0;   // feasible candidates scored for this stone
  Pose pose;                    // exact: the orientation's rotation and the translation
};

struct HeightmapPackResult {
  std::vector<Pose> orientations;           // the orientation set, in order
  long columns_x = 0, columns_y = 0;        // grid over the container floor (origin = box min)
  std::vector<HeightmapPlacement> placed;   // in placement order
  std::vector<std::size_t> unplaced;        // tried, no feasible candidate (input indices)
  std::vector<std::size_t> untried;         // not tried: the time limit stopped the run
  bool complete = true;                     // false: time limit reached (undecided)
  Scene scene;                              // the packed scene: container + placed stones (input order)
};

// Packs the stones of `input` (a box container; stone poses in the input are ignored) one after the
// other (options.order) on the grid of closed cells [x0 + i h, x0 + (i+1) h] × [y0 + j h, y0 + (j+1) h]
// of the container floor. Errors: pitch ≤ 0, weights < 0, a mesh container (invalid_argument), an
// invalid stone mesh (its mesh_check error, item = stone index).
HeightmapPackResult pack3d_heightmap(const Scene& input, const HeightmapPackOptions& options);

// ---- building blocks (exposed for tests) --------------------------------------------------------
// One closed footprint cell of an oriented stone whose rotated bbox min x,y is at the grid origin.
struct ProfileCell {
  long i = 0, j = 0;
  Rational bottom, top;  // B°(m), T°(m) (exact or sampled)
};
struct OrientedProfile {
  Point3 shift;                  // translation taking the rotated stone's bbox min x,y to 0 (z: 0)
  Box3 box;                      // bbox of the rotated, shifted stone
  std::vector<ProfileCell> cells;  // by (j, i)
};
OrientedProfile oriented_profile(const Mesh& mesh, const Pose& orientation, const Rational& pitch, ProfileModel model);

// Per-column closed occupied intervals (sorted, disjoint, touching ones merged) over a floor at z0.
class ColumnIntervals {
 public:
  ColumnIntervals(long nx, long ny, Rational floor_z);
  const Rational& top(long i, long j) const;  // H: highest occupied z, or the floor
  // First stored interval whose interior meets the open slab (lo, hi) in column (i, j), if any.
  const std::pair<Rational, Rational>* collision(long i, long j, const Rational& lo, const Rational& hi) const;
  void insert(long i, long j, const Rational& lo, const Rational& hi);
  const std::vector<std::pair<Rational, Rational>>& intervals(long i, long j) const;

 private:
  long nx_, ny_;
  Rational floor_;
  std::vector<std::vector<std::pair<Rational, Rational>>> cols_;
};

// Lowest z ≥ z_floor at which every slab [z + B°(m), z + T°(m)] of `p` anchored at (ax, ay) meets no
// stored interval's interior (the lift: each collision raises z to the interval top − B°(m)).
Rational lowest_fit(const ColumnIntervals& cols, const OrientedProfile& p, long ax, long ay, const Rational& z_floor);

}  // namespace packoracle
