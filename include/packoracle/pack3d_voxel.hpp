// packoracle/pack3d_voxel.hpp — the exact voxel deepest-bottom-left packer with void-fill relaxation
// (issue #11, §2.2–2.4; docs/pack3d.md §pack3d voxel).
// Number model: exact rationals for every coordinate, pose and figure; voxel indices and the
// cross-correlation are exact integers. Voxels of side v are the closed boxes
// [g + k·v, g + (k+1)·v] (k ∈ Z³) of a grid with origin g. Occupancy is decided by an exact
// separating-axis box–triangle test (integer arithmetic on the scaled exact coordinates: __int128
// when a proven bit bound allows it, else GMP integers) and, for a box meeting no triangle, the exact
// point-in-solid side of its centre. No floating point decides anything.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "packoracle/certify3d.hpp"
#include "packoracle/orientations3d.hpp"
#include "packoracle/scene3d.hpp"
#include "packoracle/settle3d.hpp"

namespace packoracle {

// Which voxels a stone occupies (§2.2). closed: the closed voxel meets the closed stone (the issue's
// definition; a stone face lying on a grid plane also occupies the voxels on the other side).
// open: the open voxel meets the closed stone (equivalently the closed voxel meets the stone's
// interior). Both are conservative: stones with disjoint voxel sets have disjoint interiors.
enum class VoxelOccupancy { closed, open };
const char* to_string(VoxelOccupancy o);

// A box of voxels: indices k with lo[i] ≤ k[i] < lo[i] + n[i] (axis 0 = x, 1 = y, 2 = z).
struct VoxelGrid {
  std::array<long, 3> lo{0, 0, 0};
  std::array<long, 3> n{0, 0, 0};
  std::vector<std::uint8_t> cells;  // 1 = occupied; index ((z−lo_z)·n_x + (x−lo_x))·n_y + (y−lo_y)
  bool occupied(long x, long y, long z) const;  // false outside the box
  std::size_t count() const;                   // number of occupied voxels
};

// Exact separating-axis test of the voxel [lo, lo + (side,side,side)] against the closed triangle t:
// closed box (touching counts as meeting) or open box (touching does not). The one copy of the test.
bool voxel_meets_triangle(const Point3& lo, const Rational& side, const std::array<Point3, 3>& t, bool open_box);

// Exact conservative voxelization of a closed valid solid `mesh` on the grid with origin `origin`
// and side `side` (§2.2). `inside(p)` is the exact side (+1 in, 0 on, −1 out) of p for the solid; it
// is called only for centres of voxels whose box meets no triangle (one call per connected
// component of such voxels) and of voxels touched only on their boundary (open model). The grid is
// the tight box of the occupied voxels.
VoxelGrid voxelize_solid(const Mesh& mesh, const Point3& origin, const Rational& side, VoxelOccupancy model,
                         const std::function<int(const Point3&)>& inside);

// The free space of the container on the grid with origin = its box / bbox min and side `side`:
// voxels k ∈ [0, N) with N = ⌊extent / side⌋; a voxel is occupied (blocked) unless its closed box
// lies in the closed container (box: always; mesh: its open box meets no container triangle and its
// centre is inside).
VoxelGrid container_voxels(const Scene& scene, const Rational& side);

// The integer cross-correlation (O ⋆ M)[a] = Σ_k O[a + k]·M[k] over every anchor a that keeps the
// box of M inside the box of O: a[i] ∈ [O.lo[i] − M.lo[i], O.lo[i] + O.n[i] − M.lo[i] − M.n[i]].
// The feasible anchors (§2.2) are its zero set. Direct evaluation (no FFT).
struct Correlation {
  std::array<long, 3> a_lo{0, 0, 0};
  std::array<long, 3> count{0, 0, 0};  // anchors per axis (0 when M does not fit)
  std::vector<long> value;             // index ((a_z−a_lo_z)·count_x + (a_x−a_lo_x))·count_y + (a_y−a_lo_y)
  long at(long ax, long ay, long az) const;
};
Correlation cross_correlation(const VoxelGrid& container, const VoxelGrid& mask);

enum class VoxelOrder { volume, input };  // placement order: decreasing exact volume (ties: input), or input

struct VoxelPackOptions {
  Rational voxel;                                  // side v > 0 (required)
  AxisTurns turns = AxisTurns::z;
  std::vector<std::array<Rational, 4>> quaternions;  // user rotations (packer_orientations)
  VoxelOccupancy occupancy = VoxelOccupancy::closed;
  VoxelOrder order = VoxelOrder::volume;
  std::size_t max_rounds = 100;                    // §2.4 relaxation rounds (including the verifying round)
  bool settle = true;                              // exact translation settle (settle3d.hpp) after §2.4
  double time_limit_seconds = 0;                   // 0 = none; checked between anchor scans
};

struct VoxelStone {
  std::size_t input = 0;          // index in the input scene
  std::string id;
  bool id_is_number = false;
  bool placed = false;
  std::size_t orientation = 0;    // index into VoxelPackResult::orientations
  std::array<long, 3> anchor{0, 0, 0};  // a: the stone's local voxel 0 (at its posed bbox min) sits at container voxel a
  std::size_t voxels = 0;         // occupied voxels in this orientation
  Pose voxel_pose;                // pose at the anchor (before the settle)
  Pose pose;                      // final pose (after the settle)
  long placed_a_z = 0;            // a_z after §2.3 (before relaxation)
  std::size_t relax_moves = 0;    // times §2.4 moved the stone
  bool no_deeper_anchor = false;  // fixpoint certificate: the final round's recheck found no feasible
                                  // anchor with a smaller a_z in any orientation (others fixed)
};

struct VoxelRelaxation {
  std::size_t rounds = 0;                   // rounds run, including the final verifying round
  bool fixpoint = false;                    // the last round moved no stone (max Δa_z = 0)
  std::vector<long> max_dz_per_round;       // max Δa_z (voxel levels) of each round
  std::vector<std::size_t> moved_per_round;
};

struct VoxelPackResult {
  Rational voxel;
  VoxelOccupancy occupancy = VoxelOccupancy::closed;
  Point3 grid_origin;
  std::array<long, 3> grid{0, 0, 0};        // container voxels per axis
  std::size_t container_blocked = 0;        // blocked container voxels (mesh container)
  std::vector<Pose> orientations;
  std::vector<VoxelStone> stones;           // in input order
  std::vector<std::size_t> order;           // placement order (input indices)
  VoxelRelaxation relaxation;
  bool time_limit_hit = false;              // undecided: the scene holds the stones placed so far
  std::optional<SettleReport> settle;       // when run
  Scene scene;                              // the packed scene: placed stones only, final exact poses
  std::vector<std::size_t> scene_input;     // scene stone i = input stone scene_input[i]
  Certify3dReport certify;                  // certify3d of `scene`
  std::size_t placed_count() const;
};

// Packs the stones of `stones` (a scene whose stones carry no pose: the identity) into its
// container: §2.3 deepest-bottom-left per stone in the given order, §2.4 void-fill relaxation to the
// fixpoint, the optional settle, then certify3d. Throws Error(invalid_argument) for v ≤ 0, a stone
// with a pose or an invalid stone mesh (typed, item = stone index); Error(internal) if certify3d
// does not confirm the scene (the voxel model is conservative: that would be a bug).
VoxelPackResult pack3d_voxel(const Scene& stones, const VoxelPackOptions& options);

// §2.4 alone (exposed for tests). masks[s][o]: stone s's occupied voxels in orientation o (local
// indices); heights[s][o]: its exact height there (tie order: lower top first). slots[s]: the current
// anchor (nullopt = unplaced) and orientation, updated in place. Each round lifts every placed stone
// (in `order`) and re-places it at its deepest feasible anchor — the argmin of (a_z, height, a_x,
// a_y, orientation) over the zero set of the correlation with the others fixed — if that a_z is
// smaller; rounds repeat until one moves nothing (or max_rounds rounds ran). certified[s] (if given)
// is set when the final round's recheck proved that no deeper anchor exists for stone s.
struct VoxelSlot {
  std::optional<std::array<long, 3>> anchor;
  std::size_t orientation = 0;
  std::size_t moves = 0;  // times relax_voxels moved it
};
VoxelRelaxation relax_voxels(const VoxelGrid& container, const std::vector<std::vector<VoxelGrid>>& masks,
                             const std::vector<std::vector<Rational>>& heights, std::vector<VoxelSlot>& slots,
                             const std::vector<std::size_t>& order, std::size_t max_rounds,
                             std::vector<char>* certified = nullptr);

}  // namespace packoracle
