// Exact shortcuts in front of certify3d's corefinement (issue #12; docs/certify3d.md §pairs 0b–0c):
// identical copies (a sort, F log F) and separating-plane certificates for touching contacts.
#include "src/pack3d/plane_cert.hpp"

#include <algorithm>

#include "packoracle/predicates.hpp"

namespace packoracle::detail3d {
namespace {

using Box6 = std::array<double, 6>;

int lex_cmp(const Point3& p, const Point3& q) {
  if (int c = cmp(p.x, q.x)) return c;
  if (int c = cmp(p.y, q.y)) return c;
  return cmp(p.z, q.z);
}
Point3 minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& u, const Point3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
Rational dot(const Point3& u, const Point3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
bool is_zero(const Point3& v) { return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0; }
const Rational& coord(const Point3& p, int k) { return k == 0 ? p.x : k == 1 ? p.y : p.z; }
const fk::FNum& coord(const fk::FVec3& p, int k) { return k == 0 ? p.x : k == 1 ? p.y : p.z; }
bool boxes_meet(const Box6& a, const Box6& b) {
  return a[0] <= b[3] && b[0] <= a[3] && a[1] <= b[4] && b[1] <= a[4] && a[2] <= b[5] && b[2] <= a[5];
}

// The axis of the largest |n_k| (exact): dropping it projects the plane injectively.
int dominant_axis(const Point3& n) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (abs(coord(n, i)) > abs(coord(n, k))) k = i;
  return k;
}
Point2 project(const Point3& p, int axis) {
  return {coord(p, (axis + 1) % 3), coord(p, (axis + 2) % 3)};
}

// Each face as its vertex cycle rotated to start at the lexicographically smallest vertex.
std::vector<std::array<const Point3*, 3>> canonical_faces(const Mesh& m) {
  std::vector<std::array<const Point3*, 3>> out;
  out.reserve(m.faces.size());
  for (const auto& f : m.faces) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (lex_cmp(m.vertices[f[i]], m.vertices[f[k]]) < 0) k = i;
    out.push_back({&m.vertices[f[k]], &m.vertices[f[(k + 1) % 3]], &m.vertices[f[(k + 2) % 3]]});
  }
  auto less = [](const auto& p, const auto& q) {
    for (int i = 0; i < 3; ++i)
      if (int c = lex_cmp(*p[i], *q[i])) return c < 0;
    return false;
  };
  std::sort(out.begin(), out.end(), less);
  return out;
}

// x (on the plane of the triangle, normal ng) lies in the closed triangle.
bool in_triangle(const Point3& g0, const Point3& g1, const Point3& g2, const Point3& ng, const Point3& x) {
  const int ax = dominant_axis(ng);
  const Point2 p = project(x, ax), q0 = project(g0, ax), q1 = project(g1, ax), q2 = project(g2, ax);
  const int o0 = orientation(q0, q1, p), o1 = orientation(q1, q2, p), o2 = orientation(q2, q0, p);
  return !((o0 < 0 || o1 < 0 || o2 < 0) && (o0 > 0 || o1 > 0 || o2 > 0));
}

// The exact plane of a face, normalised so that its first nonzero normal component is 1.
struct Plane {
  Point3 n;
  Rational d;
};
std::optional<Plane> face_plane(const Mesh& m, const std::array<std::uint32_t, 3>& f) {
  const Point3& p0 = m.vertices[f[0]];
  Point3 n = cross(minus(m.vertices[f[1]], p0), minus(m.vertices[f[2]], p0));
  if (is_zero(n)) return std::nullopt;
  const Rational s = sgn(n.x) ? n.x : sgn(n.y) ? n.y : n.z;
  n.x /= s, n.y /= s, n.z /= s;
  return Plane{n, dot(n, p0)};
}
int plane_cmp(const Plane& p, const Plane& q) {
  if (int c = lex_cmp(p.n, q.n)) return c;
  return cmp(p.d, q.d);
}

// Exact sign of n·v − d, the fk image first (a zero always goes exact).
struct PlaneSide {
  const Plane& p;
  fk::FVec3 n;
  fk::FNum d;
  explicit PlaneSide(const Plane& pl)
      : p(pl), n{fk::approx(pl.n.x), fk::approx(pl.n.y), fk::approx(pl.n.z)}, d(fk::approx(pl.d)) {}
  int operator()(const Point3& v, const fk::FVec3& fv) const {
    const int s = fk::sign(fk::sub(fk::dot(n, fv), d));
    if (s != fk::kUnknown) return s;
    return sgn(Rational(dot(p.n, v) - p.d));
  }
};

// A face's part on the plane: its 1–3 vertices on it (the face lies in a closed half-space).
struct Piece {
  Point2 q[3];
  int k = 0;
  double x0, y0, x1, y1;  // outward box of the projected vertices
};
std::vector<Piece> pieces_on(const Mesh& m, const FilterMesh& f, const Box6& other, const PlaneSide& side, int axis) {
  std::vector<Piece> out;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (std::size_t i = 0; i < m.faces.size(); ++i) {
    if (!boxes_meet(f.fbox[i], other)) continue;
    Piece pc;
    pc.x0 = pc.y0 = std::numeric_limits<double>::infinity();
    pc.x1 = pc.y1 = -pc.x0;
    for (std::uint32_t w : m.faces[i]) {
      if (side(m.vertices[w], f.v[w]) != 0) continue;
      pc.q[pc.k++] = project(m.vertices[w], axis);
      pc.x0 = std::min(pc.x0, fk::lower(coord(f.v[w], u))), pc.x1 = std::max(pc.x1, fk::upper(coord(f.v[w], u)));
      pc.y0 = std::min(pc.y0, fk::lower(coord(f.v[w], v))), pc.y1 = std::max(pc.y1, fk::upper(coord(f.v[w], v)));
    }
    if (pc.k) out.push_back(pc);
  }
  std::sort(out.begin(), out.end(), [](const Piece& a, const Piece& b) { return a.x0 < b.x0; });
  return out;
}

// p in the closed convex hull of a piece (a point, a segment or a nondegenerate triangle).
bool piece_contains(const Piece& s, const Point2& p) {
  if (s.k == 1) return s.q[0] == p;
  if (s.k == 2) return on_segment(p, s.q[0], s.q[1]);
  const int o0 = orientation(s.q[0], s.q[1], p), o1 = orientation(s.q[1], s.q[2], p), o2 = orientation(s.q[2], s.q[0], p);
  return !((o0 < 0 || o1 < 0 || o2 < 0) && (o0 > 0 || o1 > 0 || o2 > 0));
}
// Two closed convex pieces meet iff a vertex of one lies in the other or two edges meet.
bool pieces_meet(const Piece& a, const Piece& b) {
  for (int i = 0; i < a.k; ++i)
    if (piece_contains(b, a.q[i])) return true;
  for (int i = 0; i < b.k; ++i)
    if (piece_contains(a, b.q[i])) return true;
  const int ea = a.k == 3 ? 3 : a.k - 1, eb = b.k == 3 ? 3 : b.k - 1;
  for (int i = 0; i < ea; ++i)
    for (int j = 0; j < eb; ++j)
      if (segments_intersect(a.q[i], a.q[(i + 1) % a.k], b.q[j], b.q[(j + 1) % b.k])) return true;
  return false;
}

}  // namespace

bool same_solid(const Mesh& a, const Mesh& b) {
  if (a.faces.size() != b.faces.size()) return false;
  const auto fa = canonical_faces(a), fb = canonical_faces(b);
  for (std::size_t i = 0; i < fa.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (*fa[i][k] != *fb[i][k]) return false;
  return true;
}

std::optional<Point3> interior_point(const Mesh& m) {
  std::vector<Point3> normal;
  normal.reserve(m.faces.size());
  for (const auto& g : m.faces)
    normal.push_back(cross(minus(m.vertices[g[1]], m.vertices[g[0]]), minus(m.vertices[g[2]], m.vertices[g[0]])));
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Point3& n = normal[f];
    if (is_zero(n)) continue;
    const auto& fv = m.faces[f];
    const Point3 c{(m.vertices[fv[0]].x + m.vertices[fv[1]].x + m.vertices[fv[2]].x) / 3,
                   (m.vertices[fv[0]].y + m.vertices[fv[1]].y + m.vertices[fv[2]].y) / 3,
                   (m.vertices[fv[0]].z + m.vertices[fv[1]].z + m.vertices[fv[2]].z) / 3};
    // t* = the smallest t > 0 at which c − t·n meets another closed face (docs/certify3d.md §5).
    std::optional<Rational> best;
    bool degenerate = false;
    for (std::size_t g = 0; g < m.faces.size() && !degenerate; ++g) {
      if (g == f || is_zero(normal[g])) continue;
      const Point3& g0 = m.vertices[m.faces[g][0]];
      const Rational num = dot(normal[g], minus(c, g0)), den = dot(normal[g], n);
      if (sgn(den) == 0) {
        degenerate = sgn(num) == 0;  // the ray runs in g's plane: try another face
        continue;
      }
      const Rational t = num / den;
      if (sgn(t) <= 0 || (best && t >= *best)) continue;
      const Point3 x{c.x - t * n.x, c.y - t * n.y, c.z - t * n.z};
      if (in_triangle(g0, m.vertices[m.faces[g][1]], m.vertices[m.faces[g][2]], normal[g], x)) best = t;
    }
    if (degenerate || !best) continue;
    const Rational h = *best / 2;
    return Point3{c.x - h * n.x, c.y - h * n.y, c.z - h * n.z};
  }
  return std::nullopt;
}

std::optional<SeparatingPlane> separating_plane(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb,
                                                bool down_only) {
  // Candidate planes: faces of one mesh whose boxes meet the other's box, deduplicated exactly.
  std::vector<Plane> all;
  for (const auto* side : {&a, &b}) {
    const Mesh& m = *side;
    const FilterMesh& f = side == &a ? fa : fb;
    const Box6& other = side == &a ? fb.box : fa.box;
    for (std::size_t i = 0; i < m.faces.size(); ++i)
      if (boxes_meet(f.fbox[i], other))
        if (auto p = face_plane(m, m.faces[i])) all.push_back(std::move(*p));
  }
  std::sort(all.begin(), all.end(), [](const Plane& p, const Plane& q) { return plane_cmp(p, q) < 0; });
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // (count, first index), most shared first
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && plane_cmp(all[i], all[j]) == 0) ++j;
    groups.emplace_back(j - i, i);
    i = j;
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::size_t budget = 16 * (a.vertices.size() + b.vertices.size());
  for (const auto& g : groups) {
    const Plane& p = all[g.second];
    const PlaneSide side(p);
    // below: a ⊂ {h ≤ 0}, b ⊂ {h ≥ 0}; above: the reverse (then the plane is reported negated).
    bool below = !down_only || sgn(p.n.z) >= 0, above = !down_only || sgn(p.n.z) <= 0;
    for (int pass = 0; pass < 2 && (below || above); ++pass) {
      const Mesh& m = pass ? b : a;
      const FilterMesh& f = pass ? fb : fa;
      for (std::size_t i = 0; i < m.vertices.size() && (below || above); ++i) {
        if (f.component[i] == ~0u) continue;  // unused vertex: not part of the solid
        if (budget == 0) return std::nullopt;
        --budget;
        const int s = side(m.vertices[i], f.v[i]);
        if (s > 0) (pass ? above : below) = false;
        if (s < 0) (pass ? below : above) = false;
      }
    }
    if (below) return SeparatingPlane{p.n, p.d};
    if (above) return SeparatingPlane{{-p.n.x, -p.n.y, -p.n.z}, -p.d};
  }
  return std::nullopt;
}

bool meet_on_plane(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb, const SeparatingPlane& sp) {
  const Plane p{sp.n, sp.d};
  const PlaneSide side(p);
  const int axis = dominant_axis(p.n);
  const std::vector<Piece> pa = pieces_on(a, fa, fb.box, side, axis), pb = pieces_on(b, fb, fa.box, side, axis);
  // Sweep over the projected x of the pieces (sorted by lower x), as in pair_filter.cpp.
  std::size_t j0 = 0;
  std::vector<std::size_t> active;
  for (const Piece& x : pa) {
    while (j0 < pb.size() && pb[j0].x0 <= x.x1) active.push_back(j0++);
    for (std::size_t k = 0; k < active.size();) {
      const Piece& y = pb[active[k]];
      if (y.x1 < x.x0) {
        active[k] = active.back(), active.pop_back();
        continue;
      }
      if (x.y0 <= y.y1 && y.y0 <= x.y1 && pieces_meet(x, y)) return true;
      ++k;
    }
  }
  return false;
}

}  // namespace packoracle::detail3d
