// packoracle/diff3d.hpp — judge a physics peer's settled scene exactly (issue #10 "diff3d and the
// Bullet peer"; docs/stability.md §diff3d).
// Number model: exact rationals. The peer's poses are read as the scene gives them (--numbers
// binary64 reads the doubles a physics engine held exactly). Interpenetration volumes are certify3d's
// exact intersection volumes, drops its exact drop distances at the peer's poses; pose differences
// against a reference scene are exact.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packoracle/certify3d.hpp"
#include "packoracle/scene3d.hpp"

namespace packoracle {

struct Diff3dOverlap {
  std::size_t with = 0;  // other stone index
  Rational volume;       // exact vol(A ∩ B) > 0
};

// Pose difference of one stone, peer minus reference (matched by id).
struct Diff3dPose {
  std::size_t reference_index = 0;
  Point3 translation_delta;         // t_peer − t_ref
  Rational rotation_delta_max;      // max_ij |R_peer − R_ref|_ij
  Rational displacement_max;        // max over mesh vertices v, coordinates k of |(R_p v + t_p − R_r v − t_r)_k|
  bool same_mesh = true;            // both scenes use the same mesh text for this id
};

struct Diff3dStone {
  std::string id;
  bool valid = false, inside = false, rigid = true;
  Rational interpenetration;        // Σ exact intersection volumes with the other stones
  std::vector<Diff3dOverlap> overlaps;
  std::optional<Rational> drop;     // exact drop still available (0 when overlapping); nullopt = falls forever
  DropEvent drop_event = DropEvent::none;
  std::optional<std::size_t> drop_against;
  std::optional<Diff3dPose> pose;   // with a reference scene that has this id
};

struct Diff3dReport {
  std::vector<Diff3dStone> stones;
  // Summary (exact): a peer scene is "at rest" iff every stone is valid, inside, overlaps nothing and
  // has drop 0 (none falls forever).
  bool at_rest = false;
  std::size_t overlapping_pairs = 0, stones_with_drop = 0, stones_falling = 0, outside = 0, invalid = 0;
  Rational interpenetration_total, interpenetration_max, drop_max;
  bool has_reference = false;
  std::vector<std::string> missing_in_reference, missing_in_peer;  // ids in one scene only
  Rational translation_delta_max, displacement_max;                // over the matched stones (L∞)
  bool poses_identical = false;     // reference given: same ids and every displacement 0 and ΔR = 0
};

// certify3d (jobs threads) of the peer scene, then the per-stone judgement and the pose diff.
Diff3dReport diff3d(const Scene& peer, const Scene* reference = nullptr, unsigned jobs = 1);
// JSON writer: packoracle/diff3d_json.hpp (src/io/diff3d_json.cpp).

}  // namespace packoracle
