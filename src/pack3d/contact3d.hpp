// Private: exact contact features (issue #10, docs/stability.md §contacts) and small exact vector
// helpers shared by settle.cpp and stability.cpp. Number model: exact rationals.
#pragma once
#include <memory>
#include <vector>

#include "packoracle/settle3d.hpp"
#include "packoracle/shape.hpp"
#include "src/pack3d/drop3d.hpp"

namespace packoracle::detail3d {

Point3 sub(const Point3& a, const Point3& b);
Point3 cross(const Point3& a, const Point3& b);
Rational dot(const Point3& a, const Point3& b);
bool is_zero(const Point3& a);
// n / |first nonzero component| (same direction, exact).
Point3 canonical_direction(const Point3& n);
int dominant_axis(const Point3& n);           // axis of the largest |component|
Point2 project(const Point3& p, int drop);    // drop one axis (an affine bijection of a plane
                                              // whose normal has a nonzero `drop` component)

struct Piece {
  std::vector<Point3> points;  // 1 point, a segment, or a convex polygon
  bool normal_known = true;
  Point3 normal;               // pointing into A
};
// Exact contact pieces of two outward triangles (ta of A, tb of B); false if they cross.
bool triangle_contact(const Point3* ta, const Point3* tb, std::vector<Piece>& out);
// Groups pieces by (normal direction, plane) into hull contacts (a, b, other left to the caller).
std::vector<Contact> group_pieces(const std::vector<Piece>& pieces);
std::vector<Contact> view_contacts(const MeshView& a, const MeshView& b, bool& crossing);
std::vector<Contact> box_contacts(const Mesh& m, const Box3& box);
// Contacts of every stone with a view (null = skipped); throws invalid_argument on crossing stones.
std::vector<Contact> scene_contacts_views(const Scene& scene, const std::vector<std::unique_ptr<MeshView>>& views);

}  // namespace packoracle::detail3d
