// Exact 2D predicates (§1.1–1.2). Signs go through the filtered kernel (src/core/filtered_kernel.hpp,
// docs/filtered_kernel.md) and fall back to GMP whenever the filter cannot certify them.
#include "packoracle/predicates.hpp"

#include <algorithm>
#include <cmath>

#include "packoracle/error.hpp"
#include "src/core/filtered_kernel.hpp"
#include "src/geom2d/internal.hpp"
#include "src/geom2d/prepared.hpp"

namespace packoracle {

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return fk::orientation(a, b, c, fk::approx(a), fk::approx(b), fk::approx(c));
}

bool on_segment(const Point2& p, const Point2& s0, const Point2& s1) {
  if (fk::on_segment(fk::approx(p), fk::approx(s0), fk::approx(s1)) == 0) return false;
  if (sgn((s1.x - s0.x) * (p.y - s0.y) - (s1.y - s0.y) * (p.x - s0.x)) != 0) return false;
  return std::min(s0.x, s1.x) <= p.x && p.x <= std::max(s0.x, s1.x) && std::min(s0.y, s1.y) <= p.y &&
         p.y <= std::max(s0.y, s1.y);
}

bool segments_intersect(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  if (std::max(a0.x, a1.x) < std::min(b0.x, b1.x) || std::max(b0.x, b1.x) < std::min(a0.x, a1.x) ||
      std::max(a0.y, a1.y) < std::min(b0.y, b1.y) || std::max(b0.y, b1.y) < std::min(a0.y, a1.y))
    return false;
  const int o1 = orientation(a0, a1, b0), o2 = orientation(a0, a1, b1);
  const int o3 = orientation(b0, b1, a0), o4 = orientation(b0, b1, a1);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment(b0, a0, a1)) return true;
  if (o2 == 0 && on_segment(b1, a0, a1)) return true;
  if (o3 == 0 && on_segment(a0, b0, b1)) return true;
  if (o4 == 0 && on_segment(a1, b0, b1)) return true;
  return false;
}

bool segments_cross_properly(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  if (std::max(a0.x, a1.x) < std::min(b0.x, b1.x) || std::max(b0.x, b1.x) < std::min(a0.x, a1.x) ||
      std::max(a0.y, a1.y) < std::min(b0.y, b1.y) || std::max(b0.y, b1.y) < std::min(a0.y, a1.y))
    return false;
  const int o1 = orientation(a0, a1, b0), o2 = orientation(a0, a1, b1);
  if (o1 * o2 >= 0) return false;
  const int o3 = orientation(b0, b1, a0), o4 = orientation(b0, b1, a1);
  return o3 * o4 < 0;
}

Location locate(const Point2& p, const Ring& ring) {
  int winding = 0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    if (on_segment(p, a, b)) return Location::boundary;
    if (a.y <= p.y) {
      if (b.y > p.y && orientation(a, b, p) > 0) ++winding;
    } else if (b.y <= p.y && orientation(a, b, p) < 0) {
      --winding;
    }
  }
  return winding != 0 ? Location::inside : Location::outside;
}

Location locate(const Point2& p, const Polygon& polygon) {
  const Location outer = locate(p, polygon.outer);
  if (outer != Location::inside) return outer;
  for (const Ring& h : polygon.holes) {
    const Location l = locate(p, h);
    if (l == Location::boundary) return Location::boundary;
    if (l == Location::inside) return Location::outside;
  }
  return Location::inside;
}

namespace detail {

Point2 proper_crossing_point(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  const Rational dax = a1.x - a0.x, day = a1.y - a0.y, dbx = b1.x - b0.x, dby = b1.y - b0.y;
  const Rational den = dax * dby - day * dbx;
  const Rational t = ((b0.x - a0.x) * dby - (b0.y - a0.y) * dbx) / den;
  return {a0.x + t * dax, a0.y + t * day};
}

std::vector<Edge> edges_of(const Polygon& p) {
  std::vector<Edge> out;
  auto add = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) out.push_back({&r[i], &r[(i + 1) % r.size()]});
  };
  add(p.outer);
  for (const Ring& h : p.holes) add(h);
  return out;
}

std::vector<Rational> crossings_at(const Polygon& p, const Rational& y0) {
  std::vector<Rational> xs;
  for (const Edge& e : edges_of(p)) {
    const Point2 &a = *e.a, &b = *e.b;
    if ((a.y < y0) != (b.y < y0)) xs.push_back(a.x + (y0 - a.y) * (b.x - a.x) / (b.y - a.y));
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

std::vector<Rational> vertex_ys(const Polygon& p) {
  std::vector<Rational> ys;
  for (const Edge& e : edges_of(p)) ys.push_back(e.a->y);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  return ys;
}

namespace {
// A point strictly inside both polygons on the line y = y0 (no vertex of a or b on it), if any.
std::optional<Point2> common_point_on_line(const Polygon& a, const Polygon& b, const Rational& y0) {
  const auto xa = crossings_at(a, y0), xb = crossings_at(b, y0);
  for (size_t i = 0, j = 0; i + 1 < xa.size() && j + 1 < xb.size();) {
    const Rational& lo = std::max(xa[i], xb[j]);
    const Rational& hi = std::min(xa[i + 1], xb[j + 1]);
    if (lo < hi) return Point2{(lo + hi) / 2, y0};
    if (xa[i + 1] < xb[j + 1]) i += 2; else j += 2;
  }
  return std::nullopt;
}
}  // namespace

std::optional<Point2> witness_near(const Point2& base, const Polygon& a, const Polygon& b) {
  // Events: vertex y's of a and b, and y's of proper crossings of an edge of a with one of b. In an
  // open slab between consecutive events the edges keep their order, so int a ∩ int b meets the
  // slab iff it meets any line of it. Near base the overlap is open and nonempty, so it meets the
  // slab containing base.y, or one of the two slabs beside it when base.y is an event.
  std::optional<Rational> below, above;
  bool at_event = false;
  auto note = [&](const Rational& y) {
    if (y < base.y) {
      if (!below || *below < y) below = y;
    } else if (base.y < y) {
      if (!above || y < *above) above = y;
    } else {
      at_event = true;
    }
  };
  const auto ea = edges_of(a), eb = edges_of(b);
  for (const Edge& e : ea) note(e.a->y);
  for (const Edge& e : eb) note(e.a->y);
  // only crossings inside the vertex slab around base.y can be nearer events
  auto spans = [&](const Edge& e) {
    const Rational &y0 = std::min(e.a->y, e.b->y), &y1 = std::max(e.a->y, e.b->y);
    return (!below || *below < y1) && (!above || y0 < *above);
  };
  for (const Edge& e : ea) {
    if (!spans(e)) continue;
    for (const Edge& f : eb)
      if (spans(f) && segments_cross_properly(*e.a, *e.b, *f.a, *f.b))
        note(proper_crossing_point(*e.a, *e.b, *f.a, *f.b).y);
  }
  if (!at_event) return common_point_on_line(a, b, base.y);
  if (below)
    if (auto w = common_point_on_line(a, b, (*below + base.y) / 2)) return w;
  if (above)
    if (auto w = common_point_on_line(a, b, (base.y + *above) / 2)) return w;
  return std::nullopt;
}

Point2 interior_point(const Ring& ring) { return packoracle::interior_point(Polygon{ring, {}}); }

}  // namespace detail

Point2 interior_point(const Polygon& p) {
  // the line y0 halfway between the two lowest distinct vertex y's crosses the outer ring and no
  // vertex; the middle of its first interior interval is strictly inside (issue #14 item 7)
  const std::vector<Rational> ys = detail::vertex_ys(p);
  if (ys.size() < 2) throw Error(ErrorCode::internal, "interior_point: polygon without area");
  const Rational y0 = (ys[0] + ys[1]) / 2;
  const auto xs = detail::crossings_at(p, y0);
  if (xs.size() < 2 || !(xs[0] < xs[1])) throw Error(ErrorCode::internal, "interior_point: polygon not simple");
  return {(xs[0] + xs[1]) / 2, y0};
}

using detail::Edge;
using detail::edges_of;

static bool boxes_overlap_open(const Box2& a, const Box2& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}
static bool boxes_overlap_closed(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

std::optional<Point2> interiors_overlap(const Polygon& a, const Polygon& b) {
  if (!boxes_overlap_open(bounding_box(a), bounding_box(b))) return std::nullopt;
  return detail::interiors_overlap(detail::prepare(a), detail::prepare(b));
}

// ---- prepared direct test (issue #12 goal 1) -----------------------------------------------------
// The same three steps and search order as the all-pairs formulation (tests/core/prop_overlap_fast.cpp
// keeps it as the oracle), so the witness is the same point; only pairs whose outward-rounded boxes
// meet are examined (a proper crossing, a vertex on an edge, a point on an edge all imply that), and
// every sign filters on images computed once per polygon.
namespace detail {

namespace {
using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

std::vector<std::uint32_t> by_x0(const std::vector<fk::FBox>& b) {
  std::vector<std::uint32_t> o(b.size());
  for (std::uint32_t i = 0; i < o.size(); ++i) o[i] = i;
  std::sort(o.begin(), o.end(), [&](std::uint32_t i, std::uint32_t j) { return b[i].x0 < b[j].x0 || (b[i].x0 == b[j].x0 && i < j); });
  return o;
}

// exact orientation of (a, b, c) on cached images
inline int orient_c(const Point2& a, const Point2& b, const Point2& c, const fk::FPoint& fa, const fk::FPoint& fb,
                    const fk::FPoint& fc) {
  return fk::orientation(a, b, c, fa, fb, fc);
}
// = on_segment(p, s0, s1)
inline bool on_segment_c(const Point2& p, const Point2& s0, const Point2& s1, const fk::FPoint& fp, const fk::FPoint& f0,
                         const fk::FPoint& f1) {
  if (fk::on_segment(fp, f0, f1) == 0) return false;
  if (orient_c(s0, s1, p, f0, f1, fp) != 0) return false;
  return std::min(s0.x, s1.x) <= p.x && p.x <= std::max(s0.x, s1.x) && std::min(s0.y, s1.y) <= p.y &&
         p.y <= std::max(s0.y, s1.y);
}
// = segments_cross_properly(edge i of A, edge j of B)
bool cross_properly_c(const PreparedPolygon& A, std::uint32_t i, const PreparedPolygon& B, std::uint32_t j) {
  const Edge &e = A.edges[i], &f = B.edges[j];
  const int o1 = orient_c(*e.a, *e.b, *f.a, A.fa[i], A.fb[i], B.fa[j]);
  if (o1 == 0) return false;
  const int o2 = orient_c(*e.a, *e.b, *f.b, A.fa[i], A.fb[i], B.fb[j]);
  if (o1 * o2 >= 0) return false;
  const int o3 = orient_c(*f.a, *f.b, *e.a, B.fa[j], B.fb[j], A.fa[i]);
  if (o3 == 0) return false;
  const int o4 = orient_c(*f.a, *f.b, *e.b, B.fa[j], B.fb[j], A.fb[i]);
  return o3 * o4 < 0;
}
// sign(u − v) for exact u, v with images (fu, eu), (fv, ev)
inline int cmp_c(const Rational& u, const Rational& v, double fu, double eu, double fv, double ev) {
  const int s = fk::cmp(fu, eu, fv, ev);
  return s != fk::kUnknown ? s : cmp(u, v);
}

// Pieces of the edges of p split at the vertices of q on them, in the order of for_each_piece.
template <class Visit>
std::optional<Point2> for_each_piece_c(const PreparedPolygon& p, const PreparedPolygon& q, Visit visit) {
  const Pairs on = box_pairs(p.ebox, p.ex, q.vbox, q.vx);  // (edge of p, vertex of q) candidates
  size_t k = 0;
  for (std::uint32_t i = 0; i < p.edges.size(); ++i) {
    const size_t k0 = k;
    while (k < on.size() && on[k].first == i) ++k;
    if (!fk::meet(p.ebox[i], q.box)) continue;
    const Point2 &a = *p.edges[i].a, &b = *p.edges[i].b;
    const Box2& qb = q.exact_box;
    if (std::max(a.x, b.x) < qb.min.x || qb.max.x < std::min(a.x, b.x) || std::max(a.y, b.y) < qb.min.y ||
        qb.max.y < std::min(a.y, b.y))
      continue;
    const bool use_x = abs(b.x - a.x) >= abs(b.y - a.y);
    const Rational len = use_x ? b.x - a.x : b.y - a.y;
    std::vector<Rational> ts{Rational(0), Rational(1)};
    for (size_t t = k0; t < k; ++t) {
      const std::uint32_t v = on[t].second;
      const Point2& pv = *q.edges[v].a;
      if (on_segment_c(pv, a, b, q.fa[v], p.fa[i], p.fb[i])) ts.push_back(((use_x ? pv.x : pv.y) - (use_x ? a.x : a.y)) / len);
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    for (size_t t = 0; t + 1 < ts.size(); ++t) {
      const Rational u = (ts[t] + ts[t + 1]) / 2;
      Point2 m{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
      if (auto w = visit(m, i)) return w;
    }
  }
  return std::nullopt;
}
}  // namespace

Pairs box_pairs(const std::vector<fk::FBox>& A, const std::vector<std::uint32_t>& ax, const std::vector<fk::FBox>& B,
                const std::vector<std::uint32_t>& bx) {
  Pairs out;
  // a pair with meeting boxes is found once: from the member with the smaller x0 (A on ties)
  for (size_t s = 0, j0 = 0; s < ax.size(); ++s) {
    const fk::FBox& a = A[ax[s]];
    while (j0 < bx.size() && B[bx[j0]].x0 < a.x0) ++j0;
    for (size_t j = j0; j < bx.size() && B[bx[j]].x0 <= a.x1; ++j)
      if (fk::meet(a, B[bx[j]])) out.push_back({ax[s], bx[j]});
  }
  for (size_t s = 0, i0 = 0; s < bx.size(); ++s) {
    const fk::FBox& b = B[bx[s]];
    while (i0 < ax.size() && A[ax[i0]].x0 <= b.x0) ++i0;
    for (size_t i = i0; i < ax.size() && A[ax[i]].x0 <= b.x1; ++i)
      if (fk::meet(A[ax[i]], b)) out.push_back({ax[i], bx[s]});
  }
  std::sort(out.begin(), out.end());
  return out;
}

PreparedPolygon prepare(const Polygon& p) {
  PreparedPolygon d;
  d.poly = &p;
  d.edges = edges_of(p);
  d.ring_end.push_back(static_cast<std::uint32_t>(p.outer.size()));
  for (const Ring& h : p.holes) d.ring_end.push_back(d.ring_end.back() + static_cast<std::uint32_t>(h.size()));
  const size_t n = d.edges.size();
  d.fa.resize(n);
  for (size_t i = 0; i < n; ++i) d.fa[i] = fk::approx(*d.edges[i].a);
  d.fb.resize(n);
  for (size_t r = 0, b = 0; r < d.ring_end.size(); b = d.ring_end[r++])
    for (size_t i = b; i < d.ring_end[r]; ++i) d.fb[i] = d.fa[i + 1 < d.ring_end[r] ? i + 1 : b];
  d.ebox.resize(n);
  d.vbox.resize(n);
  for (size_t i = 0; i < n; ++i) {
    d.vbox[i] = fk::box(d.fa[i]);
    d.ebox[i] = fk::box(d.fa[i], d.fb[i]);
  }
  d.ex = by_x0(d.ebox);
  d.vx = by_x0(d.vbox);
  d.box = d.vbox.empty() ? fk::FBox{0, 0, 0, 0} : d.vbox[0];
  for (const fk::FBox& b : d.vbox) d.box = fk::join(d.box, b);
  d.exact_box = bounding_box(p);
  return d;
}

Location locate(const Point2& p, const fk::FPoint& fp, const PreparedPolygon& q) {
  const fk::FBox pb = fk::box(fp);
  if (!fk::meet(pb, q.box)) return Location::outside;
  // = locate(p, ring): an edge whose box lies wholly above, below or left of p's box neither holds
  // p nor changes the winding number of the ray to the right
  auto ring = [&](size_t b, size_t e) {
    int winding = 0;
    for (size_t i = b; i < e; ++i) {
      const fk::FBox& eb = q.ebox[i];
      if (eb.y0 > pb.y1 || eb.y1 < pb.y0 || eb.x1 < pb.x0) continue;
      const Point2 &a = *q.edges[i].a, &c = *q.edges[i].b;
      if (on_segment_c(p, a, c, fp, q.fa[i], q.fb[i])) return Location::boundary;
      const int ay = cmp_c(a.y, p.y, q.fa[i].y, q.fa[i].ey, fp.y, fp.ey);
      const int cy = cmp_c(c.y, p.y, q.fb[i].y, q.fb[i].ey, fp.y, fp.ey);
      if (ay <= 0) {
        if (cy > 0 && orient_c(a, c, p, q.fa[i], q.fb[i], fp) > 0) ++winding;
      } else if (cy <= 0 && orient_c(a, c, p, q.fa[i], q.fb[i], fp) < 0) {
        --winding;
      }
    }
    return winding != 0 ? Location::inside : Location::outside;
  };
  const Location outer = ring(0, q.ring_end[0]);
  if (outer != Location::inside) return outer;
  for (size_t r = 1; r < q.ring_end.size(); ++r) {
    const Location l = ring(q.ring_end[r - 1], q.ring_end[r]);
    if (l == Location::boundary) return Location::boundary;
    if (l == Location::inside) return Location::outside;
  }
  return Location::inside;
}

std::optional<Point2> interiors_overlap(const PreparedPolygon& pa, const PreparedPolygon& pb, bool witness) {
  const Polygon &a = *pa.poly, &b = *pb.poly;
  if (!boxes_overlap_open(pa.exact_box, pb.exact_box)) return std::nullopt;
  // 1. transversal crossings, the first in (edge of a, edge of b) order
  for (const auto& ij : box_pairs(pa.ebox, pa.ex, pb.ebox, pb.ex))
    if (cross_properly_c(pa, ij.first, pb, ij.second)) {
      const Edge &e = pa.edges[ij.first], &f = pb.edges[ij.second];
      const Point2 x = proper_crossing_point(*e.a, *e.b, *f.a, *f.b);
      if (!witness) return x;
      if (auto w = witness_near(x, a, b)) return w;
      throw Error(ErrorCode::internal, "interiors_overlap: crossing witness not found");
    }
  // 2. boundary pieces of one polygon inside the other, or shared edges with interiors on the same side
  auto piece_test = [&](const PreparedPolygon& p, const PreparedPolygon& q) {
    return for_each_piece_c(p, q, [&](const Point2& m, std::uint32_t i) -> std::optional<Point2> {
      const fk::FPoint fm = fk::approx(m);
      const Location l = locate(m, fm, q);
      bool overlap = l == Location::inside;
      if (l == Location::boundary) {
        const Edge& e = p.edges[i];
        const fk::FBox mb = fk::box(fm);
        for (size_t j = 0; j < q.edges.size(); ++j) {
          if (!fk::meet(mb, q.ebox[j])) continue;
          const Edge& f = q.edges[j];
          if (on_segment_c(m, *f.a, *f.b, fm, q.fa[j], q.fb[j]) && orient_c(*f.a, *f.b, *e.a, q.fa[j], q.fb[j], p.fa[i]) == 0 &&
              orient_c(*f.a, *f.b, *e.b, q.fa[j], q.fb[j], p.fb[i]) == 0) {
            const Rational dot = (e.b->x - e.a->x) * (f.b->x - f.a->x) + (e.b->y - e.a->y) * (f.b->y - f.a->y);
            if (dot > 0) overlap = true;
          }
        }
      }
      if (!overlap) return std::nullopt;
      if (!witness) return m;
      if (auto w = witness_near(m, a, b)) return w;
      throw Error(ErrorCode::internal, "interiors_overlap: boundary witness not found");
    });
  };
  if (auto w = piece_test(pa, pb)) return w;
  if (auto w = piece_test(pb, pa)) return w;
  return std::nullopt;
}

}  // namespace detail

bool intersects(const Polygon& a, const Polygon& b) {
  if (!boxes_overlap_closed(bounding_box(a), bounding_box(b))) return false;
  const auto ea = edges_of(a), eb = edges_of(b);
  for (const Edge& e : ea)
    for (const Edge& f : eb)
      if (segments_intersect(*e.a, *e.b, *f.a, *f.b)) return true;
  return locate(a.outer[0], b) != Location::outside || locate(b.outer[0], a) != Location::outside;
}

bool touch(const Polygon& a, const Polygon& b) { return intersects(a, b) && !interiors_overlap(a, b); }

Rational squared_distance(const Point2& p, const Point2& s0, const Point2& s1) {
  const Rational dx = s1.x - s0.x, dy = s1.y - s0.y;
  const Rational len2 = dx * dx + dy * dy;
  Rational t = len2 == 0 ? Rational(0) : ((p.x - s0.x) * dx + (p.y - s0.y) * dy) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Rational qx = s0.x + t * dx - p.x, qy = s0.y + t * dy - p.y;
  return qx * qx + qy * qy;
}

Rational squared_distance(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  if (segments_intersect(a0, a1, b0, b1)) return 0;
  Rational d = squared_distance(a0, b0, b1);
  for (const Rational& c : {squared_distance(a1, b0, b1), squared_distance(b0, a0, a1), squared_distance(b1, a0, a1)})
    if (c < d) d = c;
  return d;
}

Rational clearance2(const Polygon& a, const Polygon& b) {
  if (intersects(a, b)) return 0;
  std::optional<Rational> best;
  for (const Edge& e : edges_of(a))
    for (const Edge& f : edges_of(b)) {
      Rational d = squared_distance(*e.a, *e.b, *f.a, *f.b);
      if (!best || d < *best) best = d;
    }
  return *best;
}

Ring convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(), lex_less);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Ring h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && orientation(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orientation(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

bool contains(const Polygon& a, const Polygon& b) { return detail::contains(detail::prepare(a), detail::prepare(b)); }

namespace detail {
bool contains(const PreparedPolygon& pa, const PreparedPolygon& pb) {
  for (size_t i = 0; i < pb.edges.size(); ++i)
    if (locate(*pb.edges[i].a, pb.fa[i], pa) == Location::outside) return false;
  for (const auto& ij : box_pairs(pa.ebox, pa.ex, pb.ebox, pb.ex))
    if (cross_properly_c(pa, ij.first, pb, ij.second)) return false;
  if (for_each_piece_c(pb, pa, [&](const Point2& m, std::uint32_t) -> std::optional<Point2> {
        if (locate(m, fk::approx(m), pa) == Location::outside) return m;
        return std::nullopt;
      }))
    return false;
  // ∂B ⊆ A now; a hole of A is either wholly inside int B (then B ⊄ A) or wholly outside it.
  for (const Ring& h : pa.poly->holes) {
    const Point2 q = interior_point(h);
    if (locate(q, fk::approx(q), pb) == Location::inside) return false;
  }
  return true;
}
}  // namespace detail

}  // namespace packoracle
