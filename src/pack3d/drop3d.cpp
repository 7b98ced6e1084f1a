// Exact vertical drop distance (issue #4; docs/certify3d.md §drop). Candidate contact times come
// from the three event kinds, all exact rationals; the first candidate after which the interiors
// overlap is found by exact overlap tests at one time inside each candidate interval.
#include "src/pack3d/drop3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "packoracle/mesh_check.hpp"
#include "src/pack3d/plane_cert.hpp"
#include "src/pack3d/solid_ops.hpp"

namespace packoracle::detail3d {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A double interval certainly containing x (to_double is nearest, so one ulp each way is safe).
inline void enclose(const Rational& x, double& lo, double& hi) {
  const double d = to_double(x);
  lo = std::nextafter(d, -kInf);
  hi = std::nextafter(d, kInf);
}

DBox empty_box() {
  DBox b;
  for (int i = 0; i < 3; ++i) b.lo[i] = kInf, b.hi[i] = -kInf;
  return b;
}
void grow(DBox& b, const DBox& o) {
  for (int i = 0; i < 3; ++i) b.lo[i] = std::min(b.lo[i], o.lo[i]), b.hi[i] = std::max(b.hi[i], o.hi[i]);
}
inline bool xy_overlap(const DBox& a, const DBox& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1];
}

inline Rational orient2d(const Point3& a, const Point3& b, const Point3& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Uniform xy grid over the obstacle's features (conservative boxes).
class Grid {
 public:
  Grid(const std::vector<DBox>& boxes, const DBox& extent) : boxes_(boxes) {
    n_ = std::max<int>(1, std::min<int>(256, static_cast<int>(std::sqrt(boxes.size() / 4.0))));
    x0_ = extent.lo[0], y0_ = extent.lo[1];
    dx_ = (extent.hi[0] - extent.lo[0]) / n_, dy_ = (extent.hi[1] - extent.lo[1]) / n_;
    if (!(dx_ > 0)) dx_ = 1;
    if (!(dy_ > 0)) dy_ = 1;
    cells_.resize(static_cast<std::size_t>(n_) * n_);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      int ix0, ix1, iy0, iy1;
      range(boxes[i], ix0, ix1, iy0, iy1);
      for (int ix = ix0; ix <= ix1; ++ix)
        for (int iy = iy0; iy <= iy1; ++iy) cells_[ix * n_ + iy].push_back(static_cast<std::uint32_t>(i));
    }
    stamp_.assign(boxes.size(), 0);
  }
  // Calls f(id) once for each feature whose box meets q in xy.
  template <class F>
  void query(const DBox& q, F&& f) {
    ++now_;
    int ix0, ix1, iy0, iy1;
    range(q, ix0, ix1, iy0, iy1);
    for (int ix = ix0; ix <= ix1; ++ix)
      for (int iy = iy0; iy <= iy1; ++iy)
        for (std::uint32_t id : cells_[ix * n_ + iy]) {
          if (stamp_[id] == now_) continue;
          stamp_[id] = now_;
          if (xy_overlap(boxes_[id], q)) f(id);
        }
  }

 private:
  int clampi(double v) const { return std::max(0, std::min(n_ - 1, static_cast<int>(std::floor(v)))); }
  void range(const DBox& b, int& ix0, int& ix1, int& iy0, int& iy1) const {
    ix0 = clampi((b.lo[0] - x0_) / dx_), ix1 = clampi((b.hi[0] - x0_) / dx_);
    iy0 = clampi((b.lo[1] - y0_) / dy_), iy1 = clampi((b.hi[1] - y0_) / dy_);
  }
  const std::vector<DBox>& boxes_;
  int n_;
  double x0_, y0_, dx_, dy_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<unsigned> stamp_;
  unsigned now_ = 0;
};

struct Collector {
  const std::optional<Rational>& stop;
  std::vector<std::pair<Rational, DropEvent>> out;
  void add(const Rational& t, DropEvent k) {
    if (sgn(t) < 0) return;
    if (stop && t >= *stop) return;
    out.emplace_back(t, k);
  }
};

// Height of the plane of face f (non-vertical: det ≠ 0) over (x, y), if (x, y) is in the closed
// projected triangle. Barycentric: λi = orient2d(...)/det (§2 drop, vertex–face).
bool height_over(const Mesh& m, const std::array<std::uint32_t, 3>& f, const Rational& det, const Point3& p,
                 Rational& z) {
  const Point3 &q0 = m.vertices[f[0]], &q1 = m.vertices[f[1]], &q2 = m.vertices[f[2]];
  const int s = sgn(det);
  const Rational l0 = orient2d(p, q1, q2);
  if (sgn(l0) * s < 0) return false;
  const Rational l1 = orient2d(q0, p, q2);
  if (sgn(l1) * s < 0) return false;
  const Rational l2 = orient2d(q0, q1, p);
  if (sgn(l2) * s < 0) return false;
  z = (l0 * q0.z + l1 * q1.z + l2 * q2.z) / det;
  return true;
}

inline bool double_z_possible(const DBox& a, const DBox& b, const std::optional<double>& stop_hi) {
  // t = z_a − z_b over points of the two features: impossible if certainly < 0 or certainly ≥ stop
  // (the second test keeps a relative margin for the rounding of the double subtraction).
  if (a.hi[2] < b.lo[2]) return false;
  if (stop_hi) {
    const double gap = a.lo[2] - b.hi[2];
    if (gap - *stop_hi > 1e-9 * (std::fabs(a.lo[2]) + std::fabs(b.hi[2]) + std::fabs(*stop_hi)) + 1e-300) return false;
  }
  return true;
}

// Edge a = (p0,p1) of the moving mesh against edge b = (q0,q1) of the obstacle (§2 drop, edge–edge).
void edge_edge(const Point3& p0, const Point3& p1, const Point3& q0, const Point3& q1, Collector& c) {
  const Rational dax = p1.x - p0.x, day = p1.y - p0.y, dbx = q1.x - q0.x, dby = q1.y - q0.y;
  const bool a_vert = sgn(dax) == 0 && sgn(day) == 0, b_vert = sgn(dbx) == 0 && sgn(dby) == 0;
  const DropEvent k = DropEvent::edge_edge;
  if (a_vert && b_vert) {
    if (p0.x != q0.x || p0.y != q0.y) return;
    const Rational amin = std::min(p0.z, p1.z), amax = std::max(p0.z, p1.z);
    const Rational bmin = std::min(q0.z, q1.z), bmax = std::max(q0.z, q1.z);
    c.add(amin - bmax, k);
    c.add(amax - bmin, k);
    return;
  }
  const Rational wx = q0.x - p0.x, wy = q0.y - p0.y;
  if (a_vert) {  // point (p0.x, p0.y) on segment b?
    if (sgn(Rational(wx * dby - wy * dbx)) != 0) return;
    const Rational u = -(wx * dbx + wy * dby) / (dbx * dbx + dby * dby);
    if (sgn(u) < 0 || u > 1) return;
    const Rational zb = q0.z + u * (q1.z - q0.z);
    c.add(std::min(p0.z, p1.z) - zb, k);
    c.add(std::max(p0.z, p1.z) - zb, k);
    return;
  }
  if (b_vert) {
    if (sgn(Rational(wx * day - wy * dax)) != 0) return;
    const Rational s = (wx * dax + wy * day) / (dax * dax + day * day);
    if (sgn(s) < 0 || s > 1) return;
    const Rational za = p0.z + s * (p1.z - p0.z);
    c.add(za - std::max(q0.z, q1.z), k);
    c.add(za - std::min(q0.z, q1.z), k);
    return;
  }
  const Rational den = dax * dby - day * dbx;
  if (sgn(den) != 0) {
    const Rational s = (wx * dby - wy * dbx) / den;
    if (sgn(s) < 0 || s > 1) return;
    const Rational u = (wx * day - wy * dax) / den;
    if (sgn(u) < 0 || u > 1) return;
    c.add(p0.z + s * (p1.z - p0.z) - (q0.z + u * (q1.z - q0.z)), k);
    return;
  }
  if (sgn(Rational(wx * day - wy * dax)) != 0) return;  // parallel, not collinear
  // Collinear projections: the extreme gaps are at endpoints lying on the other segment.
  const Rational la = dax * dax + day * day, lb = dbx * dbx + dby * dby;
  for (const Point3* p : {&p0, &p1}) {
    const Rational u = ((p->x - q0.x) * dbx + (p->y - q0.y) * dby) / lb;
    if (sgn(u) >= 0 && u <= 1) c.add(p->z - (q0.z + u * (q1.z - q0.z)), k);
  }
  for (const Point3* q : {&q0, &q1}) {
    const Rational s = ((q->x - p0.x) * dax + (q->y - p0.y) * day) / la;
    if (sgn(s) >= 0 && s <= 1) c.add(p0.z + s * (p1.z - p0.z) - q->z, k);
  }
}

Mesh shifted_down(const Mesh& m, const Rational& t) {
  Mesh out = m;
  for (Point3& v : out.vertices) v.z -= t;
  return out;
}

}  // namespace

MeshView::MeshView(const Mesh& m) : mesh(&m) {
  vbox.resize(m.vertices.size());
  used.assign(m.vertices.size(), 0);
  for (const auto& f : m.faces)
    for (auto v : f) used[v] = 1;
  box = empty_box();
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Point3& p = m.vertices[i];
    enclose(p.x, vbox[i].lo[0], vbox[i].hi[0]);
    enclose(p.y, vbox[i].lo[1], vbox[i].hi[1]);
    enclose(p.z, vbox[i].lo[2], vbox[i].hi[2]);
  }
  std::set<std::array<std::uint32_t, 2>> es;
  fbox.reserve(m.faces.size());
  face_det_xy.reserve(m.faces.size());
  for (const auto& f : m.faces) {
    DBox b = empty_box();
    for (int k = 0; k < 3; ++k) {
      grow(b, vbox[f[k]]);
      std::uint32_t a = f[k], c = f[(k + 1) % 3];
      es.insert({std::min(a, c), std::max(a, c)});
    }
    fbox.push_back(b);
    grow(box, b);
    face_det_xy.push_back(orient2d(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]));
  }
  edges.assign(es.begin(), es.end());
  for (const auto& e : edges) {
    DBox b = vbox[e[0]];
    grow(b, vbox[e[1]]);
    ebox.push_back(b);
  }
  if (!m.faces.empty()) {
    const Box3 bb = bounding_box(m);
    min_z = bb.min.z, max_z = bb.max.z;
  }
  volume = mesh_volume(m);
  filter = filter_mesh(m);
}

std::vector<std::pair<Rational, DropEvent>> drop_candidates(const MeshView& A, const MeshView& B,
                                                           const std::optional<Rational>& stop) {
  Collector col{stop, {}};
  std::optional<double> stop_hi;
  if (stop) {
    double lo, hi;
    enclose(*stop, lo, hi);
    stop_hi = hi;
  }
  const Mesh &ma = *A.mesh, &mb = *B.mesh;
  if (!xy_overlap(A.box, B.box)) return {};
  // vertex (A) over face (B)
  {
    Grid g(B.fbox, B.box);
    for (std::size_t i = 0; i < ma.vertices.size(); ++i) {
      const DBox& vb = A.vbox[i];
      if (!A.used[i] || !xy_overlap(vb, B.box)) continue;
      g.query(vb, [&](std::uint32_t f) {
        if (sgn(B.face_det_xy[f]) == 0 || !double_z_possible(vb, B.fbox[f], stop_hi)) return;
        Rational z;
        if (height_over(mb, mb.faces[f], B.face_det_xy[f], ma.vertices[i], z))
          col.add(ma.vertices[i].z - z, DropEvent::vertex_face);
      });
    }
  }
  // face (A) over vertex (B)
  {
    Grid g(A.fbox, A.box);
    for (std::size_t i = 0; i < mb.vertices.size(); ++i) {
      const DBox& vb = B.vbox[i];
      if (!B.used[i] || !xy_overlap(vb, A.box)) continue;
      g.query(vb, [&](std::uint32_t f) {
        if (sgn(A.face_det_xy[f]) == 0 || !double_z_possible(A.fbox[f], vb, stop_hi)) return;
        Rational z;
        if (height_over(ma, ma.faces[f], A.face_det_xy[f], mb.vertices[i], z))
          col.add(z - mb.vertices[i].z, DropEvent::face_vertex);
      });
    }
  }
  // edge (A) – edge (B)
  {
    Grid g(B.ebox, B.box);
    for (std::size_t i = 0; i < A.edges.size(); ++i) {
      const DBox& eb = A.ebox[i];
      if (!xy_overlap(eb, B.box)) continue;
      g.query(eb, [&](std::uint32_t j) {
        if (!double_z_possible(eb, B.ebox[j], stop_hi)) return;
        edge_edge(ma.vertices[A.edges[i][0]], ma.vertices[A.edges[i][1]], mb.vertices[B.edges[j][0]],
                  mb.vertices[B.edges[j][1]], col);
      });
    }
  }
  auto& v = col.out;
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return static_cast<int>(a.second) < static_cast<int>(b.second);
  });
  std::vector<std::pair<Rational, DropEvent>> out;
  for (auto& e : v)
    if (out.empty() || out.back().first != e.first) out.push_back(std::move(e));
  return out;
}

std::optional<DropHit> drop_time(const MeshView& A, const MeshView& B, bool complement,
                                 const std::optional<Rational>& stop) {
  if (stop && sgn(*stop) <= 0) return std::nullopt;  // nothing can come before t = 0
  // Issue #12: a face plane with A below-or-beside it and B above-or-beside it (n_z ≥ 0 toward B)
  // keeps separating A − t·e_z from B for every t ≥ 0: no contact ends the drop (a sliding wall).
  if (!complement && separating_plane(*A.mesh, A.filter, *B.mesh, B.filter, true)) return std::nullopt;
  const auto cand = drop_candidates(A, B, stop);
  // Contact at t = 0 is only a candidate if an event says so; c0 = 0 is the start either way.
  const bool contact_at_zero = !cand.empty() && sgn(cand.front().first) == 0;
  std::vector<std::pair<Rational, DropEvent>> c;
  if (!contact_at_zero) c.emplace_back(Rational(0), DropEvent::none);
  c.insert(c.end(), cand.begin(), cand.end());
  std::optional<ExactSolid> sa, sb;
  auto overlaps_at = [&](const Rational& t) {
    // Exact: interiors of (A − t e_z) and B overlap (complement: A − t e_z leaves the container).
    if (!sa) sa.emplace(*A.mesh), sb.emplace(*B.mesh);
    double tlo, thi;
    enclose(t, tlo, thi);
    const Mesh& ma = *A.mesh;
    const Mesh& mb = *B.mesh;
    for (std::size_t i = 0; i < ma.vertices.size(); ++i) {
      const DBox& vb = A.vbox[i];
      if (!A.used[i]) continue;
      if (!complement && (vb.hi[2] - tlo < B.box.lo[2] || !xy_overlap(vb, B.box))) continue;
      const Point3& v = ma.vertices[i];
      const int s = sb->side({v.x, v.y, v.z - t});
      if (complement ? s < 0 : s > 0) return true;
    }
    if (!complement) {
      for (std::size_t i = 0; i < mb.vertices.size(); ++i) {
        const DBox& vb = B.vbox[i];
        if (!B.used[i] || vb.hi[2] + thi < A.box.lo[2] || !xy_overlap(vb, A.box)) continue;
        const Point3& w = mb.vertices[i];
        if (sa->side({w.x, w.y, w.z + t}) > 0) return true;
      }
    }
    const Mesh at = shifted_down(ma, t);
    // Issue #12: a separating face plane at this t proves "no overlap" without corefinement.
    if (!complement && separating_plane(at, filter_mesh(at), mb, B.filter)) return false;
    const SolidIntersection x = intersect_solids(at, mb, false);
    return complement ? x.volume < A.volume : sgn(x.volume) > 0;
  };
  for (std::size_t j = 0; j < c.size(); ++j) {
    // The first interval (0, c1) needs no test when t = 0 is not a candidate: no feature contact
    // begins or ends at 0, so the overlap status just after 0 is the status at 0 (none).
    if (j == 0 && !contact_at_zero) continue;
    Rational sample;
    if (j + 1 < c.size()) sample = (c[j].first + c[j + 1].first) / 2;
    else if (stop) sample = (c[j].first + *stop) / 2;
    else sample = c[j].first + 1;
    if (overlaps_at(sample)) {
      DropHit h;
      h.t = c[j].first;
      h.event = c[j].second;
      return h;
    }
  }
  return std::nullopt;
}

}  // namespace packoracle::detail3d
