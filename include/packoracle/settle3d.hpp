// packoracle/settle3d.hpp — exact contacts and the deterministic drop-to-contact settle (§2.6,
// issue #10; docs/stability.md).
// Number model: exact rationals. Contact points are exact intersection points of the two closed
// posed surfaces; normals are exact rational vectors (face normals from exact cross products, NOT
// normalised). The settle moves stones by pure vertical translations (no rotation, no tipping): each
// pose's translation stays an exact rational.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "packoracle/scene3d.hpp"

namespace packoracle {

// What stone `a` touches: another stone, a face of the box container, or a mesh container.
enum class ContactOther { stone, floor, wall, ceiling, container };
const char* to_string(ContactOther o);
enum class ContactKind { point, segment, polygon };
const char* to_string(ContactKind k);

// One contact feature: a point, a segment or a convex polygon (vertices in order) in one plane, with
// one exact outward normal of the other body (pointing into stone `a`). For a touching pair (a, b)
// with a < b the contact is stored once, with a the lower index. normal_known = false: the two
// surfaces meet only at a vertex/edge configuration with no supporting face or edge–edge plane
// (docs/stability.md §contacts); such a contact has no normal and stability answers undecided.
struct Contact {
  std::size_t a = 0;
  ContactOther other = ContactOther::stone;
  std::size_t b = 0;   // stone index when other == stone
  std::string wall;    // "x_min", "x_max", "y_min", "y_max" when other == wall
  ContactKind kind = ContactKind::point;
  std::vector<Point3> points;
  bool normal_known = true;
  Point3 normal;       // exact, not normalised
};

// All contacts of the scene (exact): touching stone pairs (closed bounding boxes meet), stone–floor,
// stone–wall and stone–ceiling of a box container, stone–container surface of a mesh container.
// Ordered by a, then its container contacts, then the stones b > a. Stones listed in `skip` (e.g. overlapping ones) are left out.
// Pairs whose triangles cross (an overlap) are not contacts: callers classify overlaps first.
std::vector<Contact> scene_contacts(const Scene& scene, const std::vector<char>& skip = {});
// The contacts between two closed posed solids (a touches b from outside); a = 0, b = 1 in the result.
std::vector<Contact> pair_contacts(const Mesh& a, const Mesh& b);

enum class SettleOrder { lowest_first, input };

struct SettleOptions {
  SettleOrder order = SettleOrder::lowest_first;
  std::size_t max_rounds = 1000;
};

struct SettleStone {
  std::string id;
  Rational drop;                              // total downward translation applied (≥ 0)
  Point3 translation;                         // final pose translation (exact)
  std::optional<std::size_t> overlapping;     // overlapped this stone at the start: left in place
  std::optional<Rational> final_drop;         // exact drop distance in the last round (0 at the fixpoint);
                                              // nullopt = no obstacle below (falls forever: not moved)
};

struct SettleReport {
  bool fixpoint = false;               // the last round moved nothing and every final_drop is 0
  std::size_t rounds = 0;              // rounds run, including the final verifying round
  std::vector<std::size_t> moved_per_round;
  std::vector<SettleStone> stones;
  std::vector<Contact> contacts;       // of the settled scene (overlapping stones left out)
  std::vector<std::pair<std::size_t, std::size_t>> overlaps_at_start;
};

// Runs the exact drop-to-contact fixpoint on `scene` IN PLACE (poses and placed meshes are updated).
// Round: stones in the given order (lowest-first: by current bbox min z, then input index); each is
// translated by (0, 0, −d) with d its exact drop distance against the floor / container and every
// other stone at its current pose. Stops after a round that moves nothing (fixpoint) or after
// max_rounds rounds (fixpoint = false). Throws invalid_argument for an invalid stone mesh.
SettleReport settle(Scene& scene, const SettleOptions& options = {});

}  // namespace packoracle
