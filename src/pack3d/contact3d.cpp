// Exact contact features of touching closed meshes (issue #10, docs/stability.md §contacts).
// Every touching triangle pair (one triangle of each surface) gives its exact intersection: a point,
// a segment or a coplanar convex polygon, with the normal of the plane that separates the two
// triangles there (a face plane, or the plane of two crossing edges). The pieces of one pair are
// grouped by (normal direction, plane) and each group is reported by the vertices of its convex hull
// (a force anywhere on the group is a convex combination of forces at those vertices).
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "packoracle/mesh_check.hpp"
#include "packoracle/predicates.hpp"
#include "packoracle/settle3d.hpp"
#include "src/pack3d/contact3d.hpp"
#include "src/pack3d/drop3d.hpp"

namespace packoracle {

const char* to_string(ContactOther o) {
  switch (o) {
    case ContactOther::stone: return "stone";
    case ContactOther::floor: return "floor";
    case ContactOther::wall: return "wall";
    case ContactOther::ceiling: return "ceiling";
    case ContactOther::container: return "container";
  }
  return "?";
}
const char* to_string(ContactKind k) {
  switch (k) {
    case ContactKind::point: return "point";
    case ContactKind::segment: return "segment";
    case ContactKind::polygon: return "polygon";
  }
  return "?";
}

namespace detail3d {

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const Point3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

Point3 canonical_direction(const Point3& n) {
  const Rational& f = sgn(n.x) != 0 ? n.x : sgn(n.y) != 0 ? n.y : n.z;
  const Rational s = abs(f);
  return {n.x / s, n.y / s, n.z / s};
}

int dominant_axis(const Point3& n) {
  const Rational ax = abs(n.x), ay = abs(n.y), az = abs(n.z);
  if (az >= ax && az >= ay) return 2;
  return ay >= ax ? 1 : 0;
}

Point2 project(const Point3& p, int drop) {
  if (drop == 0) return {p.y, p.z};
  if (drop == 1) return {p.z, p.x};
  return {p.x, p.y};
}

namespace {

const Rational& coord(const Point3& p, int k) { return k == 0 ? p.x : k == 1 ? p.y : p.z; }

Point3 lerp(const Point3& p, const Point3& q, const Rational& u) {
  return {p.x + u * (q.x - p.x), p.y + u * (q.y - p.y), p.z + u * (q.z - p.z)};
}

Rational orient(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Clips the (possibly degenerate: 1 or 2 points) convex polygon `poly`, lying in the plane of
// triangle t, by t (Sutherland–Hodgman in the projection that drops axis `drop`); exact.
std::vector<Point3> clip_by_triangle(std::vector<Point3> poly, const Point3* t, int drop) {
  Point2 q[3] = {project(t[0], drop), project(t[1], drop), project(t[2], drop)};
  const int s = sgn(orient(q[0], q[1], q[2]));
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const Point2 &e0 = q[e], &e1 = q[(e + 1) % 3];
    std::vector<Point3> out;
    const std::size_t n = poly.size();
    auto side = [&](const Point3& p) -> Rational { return orient(e0, e1, project(p, drop)) * s; };
    if (n == 1) {
      if (sgn(side(poly[0])) >= 0) out = poly;
    } else if (n == 2) {  // a segment
      const Rational dp = side(poly[0]), dr = side(poly[1]);
      if (sgn(dp) >= 0 && sgn(dr) >= 0) out = poly;
      else if (sgn(dp) >= 0) out = {poly[0], lerp(poly[0], poly[1], dp / (dp - dr))};
      else if (sgn(dr) >= 0) out = {lerp(poly[0], poly[1], dp / (dp - dr)), poly[1]};
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const Point3 &p = poly[i], &r = poly[(i + 1) % n];
        const Rational dp = side(p), dr = side(r);
        if (sgn(dp) >= 0) out.push_back(p);
        if ((sgn(dp) > 0 && sgn(dr) < 0) || (sgn(dp) < 0 && sgn(dr) > 0)) out.push_back(lerp(p, r, dp / (dp - dr)));
      }
    }
    // dedupe consecutive duplicates
    std::vector<Point3> d;
    for (const Point3& p : out)
      if (d.empty() || d.back() != p) d.push_back(p);
    while (d.size() > 1 && d.front() == d.back()) d.pop_back();
    poly = std::move(d);
  }
  return poly;
}

// Points of triangle t in its plane where the signed distances s are zero (1, 2 or 3 points).
std::vector<Point3> on_plane(const Point3* t, const int* s) {
  std::vector<Point3> out;
  for (int i = 0; i < 3; ++i)
    if (s[i] == 0) out.push_back(t[i]);
  return out;
}

// Intersection of triangle t (straddling the plane: signs s) with that plane: a segment [p, q].
void plane_cut(const Point3* t, const Rational* d, const int* s, Point3& p, Point3& q) {
  std::vector<Point3> pts;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (s[i] == 0) pts.push_back(t[i]);
    if (s[i] * s[j] < 0) pts.push_back(lerp(t[i], t[j], d[i] / (d[i] - d[j])));
  }
  p = pts.front(), q = pts.back();
}

// p on the relative interior of an edge of t (not a vertex)? Returns the edge direction.
bool on_edge_interior(const Point3& p, const Point3* t, Point3& dir, Point3& other) {
  for (int i = 0; i < 3; ++i) {
    const Point3 &a = t[i], &b = t[(i + 1) % 3];
    if (p == a || p == b) return false;
    const Point3 d = sub(b, a);
    if (!is_zero(cross(d, sub(p, a)))) continue;
    const Rational u = dot(sub(p, a), d);
    if (sgn(u) > 0 && u < dot(d, d)) {
      dir = d, other = t[(i + 2) % 3];
      return true;
    }
  }
  return false;
}

}  // namespace

// Pieces of the contact between triangle ta (of the solid A) and tb (of B), both outward.
// Appends to `out`; returns false if the triangles cross (interiors of A and B overlap there).
bool triangle_contact(const Point3* ta, const Point3* tb, std::vector<Piece>& out) {
  const Point3 n1 = cross(sub(ta[1], ta[0]), sub(ta[2], ta[0]));
  const Point3 n2 = cross(sub(tb[1], tb[0]), sub(tb[2], tb[0]));
  Rational ds[3], dt[3];
  int s[3], t[3];
  int spos = 0, sneg = 0, tpos = 0, tneg = 0;
  for (int i = 0; i < 3; ++i) {
    ds[i] = dot(n2, sub(ta[i], tb[0]));
    dt[i] = dot(n1, sub(tb[i], ta[0]));
    s[i] = sgn(ds[i]), t[i] = sgn(dt[i]);
    spos += s[i] > 0, sneg += s[i] < 0, tpos += t[i] > 0, tneg += t[i] < 0;
  }
  if (spos == 3 || sneg == 3 || tpos == 3 || tneg == 3) return true;  // disjoint
  if (spos == 0 && sneg == 0) {                                         // coplanar
    std::vector<Point3> poly = clip_by_triangle({ta[0], ta[1], ta[2]}, tb, dominant_axis(n2));
    if (poly.empty()) return true;
    if (sgn(dot(n1, n2)) > 0) {  // same orientation: the solids overlap iff the common part has area
      for (std::size_t j = 1; j < poly.size(); ++j)
        for (std::size_t k = j + 1; k < poly.size(); ++k)
          if (!is_zero(cross(sub(poly[j], poly[0]), sub(poly[k], poly[0])))) {
            return false;
          }
      return true;  // side-by-side faces meeting along an edge: the contact is seen by other faces
    }
    out.push_back({std::move(poly), true, n2});
    return true;
  }
  bool any = false;
  if (sneg == 0) {  // A's triangle touches B's plane from outside along its zero-distance feature
    std::vector<Point3> f = clip_by_triangle(on_plane(ta, s), tb, dominant_axis(n2));
    if (!f.empty()) out.push_back({std::move(f), true, n2}), any = true;
  }
  if (tneg == 0) {
    std::vector<Point3> f = clip_by_triangle(on_plane(tb, t), ta, dominant_axis(n1));
    if (!f.empty()) out.push_back({std::move(f), true, Point3{-n1.x, -n1.y, -n1.z}}), any = true;
  }
  if (any || spos == 0 || tpos == 0) return true;  // one-sided from behind: seen by a neighbouring face
  // Both triangles straddle the other's plane: their cuts lie on the line of the two planes.
  Point3 p1, q1, p2, q2;
  plane_cut(ta, ds, s, p1, q1);
  plane_cut(tb, dt, t, p2, q2);
  const Point3 d = cross(n1, n2);
  if (is_zero(d)) return true;
  auto par = [&](const Point3& p) { return dot(d, p); };
  const Point3* lo1 = par(p1) <= par(q1) ? &p1 : &q1;
  const Point3* hi1 = lo1 == &p1 ? &q1 : &p1;
  const Point3* lo2 = par(p2) <= par(q2) ? &p2 : &q2;
  const Point3* hi2 = lo2 == &p2 ? &q2 : &p2;
  const Point3& lo = par(*lo1) >= par(*lo2) ? *lo1 : *lo2;
  const Point3& hi = par(*hi1) <= par(*hi2) ? *hi1 : *hi2;
  const int c = sgn(Rational(par(hi) - par(lo)));
  if (c < 0) return true;
  if (c > 0) return false;  // a segment through both interiors: the surfaces cross
  // A single point: an edge–edge contact when it is interior to an edge of each triangle.
  Point3 e1, a3, e2, b3;
  Piece pc{{lo}, false, {0, 0, 0}};
  if (on_edge_interior(lo, ta, e1, a3) && on_edge_interior(lo, tb, e2, b3)) {
    Point3 m = cross(e1, e2);
    if (!is_zero(m)) {
      if (sgn(dot(m, sub(a3, lo))) < 0) m = {-m.x, -m.y, -m.z};
      if (sgn(dot(m, sub(b3, lo))) > 0) return false;  // not separated: crossing
      pc.normal_known = true, pc.normal = m;
    }
  }
  out.push_back(std::move(pc));
  return true;
}

namespace {

struct GroupKey {
  Point3 n;  // canonical direction
  Rational offset;
  bool operator<(const GroupKey& o) const {
    return std::tie(n.x, n.y, n.z, offset) < std::tie(o.n.x, o.n.y, o.n.z, o.offset);
  }
};
bool point_less(const Point3& a, const Point3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); }
struct PointLess {
  bool operator()(const Point3& a, const Point3& b) const { return point_less(a, b); }
};

}  // namespace

// One contact from coplanar points with a known normal: the vertices of their convex hull.
Contact hull_contact(const std::vector<Point3>& pts, const Point3& normal) {
  Contact c;
  c.normal = normal;
  const int drop = dominant_axis(normal);
  std::map<std::pair<Rational, Rational>, Point3> back;
  std::vector<Point2> p2;
  for (const Point3& p : pts) {
    const Point2 q = project(p, drop);
    if (back.emplace(std::make_pair(q.x, q.y), p).second) p2.push_back(q);
  }
  Ring h = convex_hull(p2);
  // CCW in the projection; make it CCW about the normal (the projection may flip orientation).
  const int flip = drop == 0 ? sgn(normal.x) : drop == 1 ? sgn(normal.y) : sgn(normal.z);
  if (flip < 0) std::reverse(h.begin(), h.end());
  for (const Point2& q : h) c.points.push_back(back.at({q.x, q.y}));
  if (c.points.empty() && !pts.empty()) c.points.push_back(pts.front());
  c.kind = c.points.size() == 1 ? ContactKind::point : c.points.size() == 2 ? ContactKind::segment : ContactKind::polygon;
  return c;
}

std::vector<Contact> group_pieces(const std::vector<Piece>& pieces) {
  std::map<GroupKey, std::set<Point3, PointLess>> groups;
  std::set<Point3, PointLess> known, unknown;
  for (const Piece& pc : pieces) {
    if (!pc.normal_known) {
      for (const Point3& p : pc.points) unknown.insert(p);
      continue;
    }
    const Point3 n = canonical_direction(pc.normal);
    auto& g = groups[GroupKey{n, dot(n, pc.points.front())}];
    for (const Point3& p : pc.points) g.insert(p), known.insert(p);
  }
  std::vector<Contact> out;
  for (const auto& [key, pts] : groups) out.push_back(hull_contact({pts.begin(), pts.end()}, key.n));
  for (const Point3& p : unknown) {
    if (known.count(p)) continue;
    Contact c;
    c.points = {p};
    c.normal_known = false;
    c.normal = {0, 0, 0};
    out.push_back(std::move(c));
  }
  return out;
}

namespace {
inline bool dbox_meet(const DBox& a, const DBox& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}
}  // namespace

std::vector<Contact> view_contacts(const MeshView& A, const MeshView& B, bool& crossing) {
  crossing = false;
  std::vector<Contact> none;
  if (!dbox_meet(A.box, B.box)) return none;
  std::vector<std::uint32_t> fa, fb;
  for (std::uint32_t i = 0; i < A.fbox.size(); ++i)
    if (dbox_meet(A.fbox[i], B.box)) fa.push_back(i);
  for (std::uint32_t j = 0; j < B.fbox.size(); ++j)
    if (dbox_meet(B.fbox[j], A.box)) fb.push_back(j);
  std::sort(fb.begin(), fb.end(), [&](std::uint32_t x, std::uint32_t y) { return B.fbox[x].lo[0] < B.fbox[y].lo[0]; });
  std::vector<Piece> pieces;
  const Mesh &ma = *A.mesh, &mb = *B.mesh;
  for (std::uint32_t i : fa) {
    const DBox& ba = A.fbox[i];
    for (std::uint32_t j : fb) {
      const DBox& bb = B.fbox[j];
      if (bb.lo[0] > ba.hi[0]) break;
      if (!dbox_meet(ba, bb)) continue;
      const Point3 ta[3] = {ma.vertices[ma.faces[i][0]], ma.vertices[ma.faces[i][1]], ma.vertices[ma.faces[i][2]]};
      const Point3 tb[3] = {mb.vertices[mb.faces[j][0]], mb.vertices[mb.faces[j][1]], mb.vertices[mb.faces[j][2]]};
      if (!triangle_contact(ta, tb, pieces)) crossing = true;
    }
  }
  return group_pieces(pieces);
}

// Contacts of stone `a` with the planes of a box container: the vertices on each plane.
std::vector<Contact> box_contacts(const Mesh& m, const Box3& box) {
  struct Plane {
    int axis;
    bool is_max;
    ContactOther other;
    const char* wall;
  };
  const Plane planes[] = {{2, false, ContactOther::floor, ""},   {0, false, ContactOther::wall, "x_min"},
                          {0, true, ContactOther::wall, "x_max"}, {1, false, ContactOther::wall, "y_min"},
                          {1, true, ContactOther::wall, "y_max"}, {2, true, ContactOther::ceiling, ""}};
  std::vector<char> used(m.vertices.size(), 0);
  for (const auto& f : m.faces)
    for (auto v : f) used[v] = 1;
  std::vector<Contact> out;
  for (const Plane& pl : planes) {
    const Rational& level = coord(pl.is_max ? box.max : box.min, pl.axis);
    std::vector<Point3> pts;
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      if (used[i] && coord(m.vertices[i], pl.axis) == level) pts.push_back(m.vertices[i]);
    if (pts.empty()) continue;
    Point3 n{0, 0, 0};
    const int sgnv = pl.is_max ? -1 : 1;
    (pl.axis == 0 ? n.x : pl.axis == 1 ? n.y : n.z) = sgnv;
    Contact c = hull_contact(pts, n);
    c.other = pl.other;
    c.wall = pl.wall;
    out.push_back(std::move(c));
  }
  return out;
}

Mesh flipped(const Mesh& m) {
  Mesh out = m;
  for (auto& f : out.faces) std::swap(f[1], f[2]);
  return out;
}

}  // namespace detail3d

std::vector<Contact> pair_contacts(const Mesh& a, const Mesh& b) {
  const detail3d::MeshView va(a), vb(b);
  bool crossing = false;
  std::vector<Contact> out = detail3d::view_contacts(va, vb, crossing);
  if (crossing) throw Error(ErrorCode::invalid_argument, "the two solids overlap (their surfaces cross): not a contact");
  for (Contact& c : out) c.a = 0, c.b = 1;
  return out;
}

std::vector<Contact> scene_contacts(const Scene& scene, const std::vector<char>& skip) {
  const std::size_t n = scene.stones.size();
  std::vector<std::unique_ptr<detail3d::MeshView>> views(n);
  for (std::size_t i = 0; i < n; ++i)
    if (skip.empty() || !skip[i]) views[i] = std::make_unique<detail3d::MeshView>(scene.stones[i].placed);
  return detail3d::scene_contacts_views(scene, views);
}

namespace detail3d {

std::vector<Contact> scene_contacts_views(const Scene& scene, const std::vector<std::unique_ptr<MeshView>>& views) {
  const std::size_t n = scene.stones.size();
  std::vector<Contact> out;
  const bool box = scene.container_kind == Scene::ContainerKind::box;
  std::unique_ptr<Mesh> inv;
  std::unique_ptr<MeshView> cview;
  if (!box) inv = std::make_unique<Mesh>(flipped(scene.container_mesh)), cview = std::make_unique<MeshView>(*inv);
  for (std::size_t i = 0; i < n; ++i) {
    if (!views[i]) continue;
    std::vector<Contact> mine;
    if (box) {
      mine = box_contacts(scene.stones[i].placed, scene.box);
    } else {
      bool crossing = false;
      mine = view_contacts(*views[i], *cview, crossing);
      for (Contact& c : mine) c.other = ContactOther::container;
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!views[j]) continue;
      bool crossing = false;
      std::vector<Contact> cs = view_contacts(*views[i], *views[j], crossing);
      if (crossing)
        throw Error(ErrorCode::invalid_argument, "stones '" + scene.stones[i].id + "' and '" + scene.stones[j].id +
                                                     "' overlap (their surfaces cross): not a contact");
      for (Contact& c : cs) c.other = ContactOther::stone, c.b = j;
      mine.insert(mine.end(), std::make_move_iterator(cs.begin()), std::make_move_iterator(cs.end()));
    }
    for (Contact& c : mine) c.a = i;
    out.insert(out.end(), std::make_move_iterator(mine.begin()), std::make_move_iterator(mine.end()));
  }
  return out;
}

}  // namespace detail3d
}  // namespace packoracle
