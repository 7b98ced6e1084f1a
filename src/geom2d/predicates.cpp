// Exact 2D predicates (§1.1–1.2). Signs go through the filtered kernel (src/core/filtered_kernel.hpp,
// docs/filtered_kernel.md) and fall back to GMP whenever the filter cannot certify them.
#include "packoracle/predicates.hpp"

#include <algorithm>
#include <cmath>

#include "packoracle/error.hpp"
#include "src/core/filtered_kernel.hpp"
#include "src/geom2d/internal.hpp"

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

// Pieces of each edge of `p`, split at the vertices of `q` lying on it; calls visit(midpoint, edge)
// for every piece; stops when visit returns a value.
template <class Visit>
static std::optional<Point2> for_each_piece(const Polygon& p, const Polygon& q, Visit visit) {
  const auto qe = edges_of(q);
  std::vector<const Point2*> qv;
  for (const Edge& e : qe) qv.push_back(e.a);
  const Box2 qbox = bounding_box(q);
  for (const Edge& e : edges_of(p)) {
    const Point2 &a = *e.a, &b = *e.b;
    Box2 ebox{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    if (!boxes_overlap_closed(ebox, qbox)) continue;
    // parameters along the edge, measured on the dominant axis
    const bool use_x = abs(b.x - a.x) >= abs(b.y - a.y);
    const Rational len = use_x ? b.x - a.x : b.y - a.y;
    std::vector<Rational> ts{Rational(0), Rational(1)};
    for (const Point2* v : qv)
      if (on_segment(*v, a, b)) ts.push_back(((use_x ? v->x : v->y) - (use_x ? a.x : a.y)) / len);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
      const Rational t = (ts[i] + ts[i + 1]) / 2;
      Point2 m{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (auto w = visit(m, e)) return w;
    }
  }
  return std::nullopt;
}

std::optional<Point2> interiors_overlap(const Polygon& a, const Polygon& b) {
  if (!boxes_overlap_open(bounding_box(a), bounding_box(b))) return std::nullopt;
  const auto ea = edges_of(a), eb = edges_of(b);
  // 1. transversal crossings
  for (const Edge& e : ea)
    for (const Edge& f : eb)
      if (segments_cross_properly(*e.a, *e.b, *f.a, *f.b)) {
        const Point2 x = detail::proper_crossing_point(*e.a, *e.b, *f.a, *f.b);
        if (auto w = detail::witness_near(x, a, b)) return w;
        throw Error(ErrorCode::internal, "interiors_overlap: crossing witness not found");
      }
  // 2. boundary pieces of one polygon inside the other, or shared edges with interiors on the same side
  auto piece_test = [&](const Polygon& p, const Polygon& q) {
    return for_each_piece(p, q, [&](const Point2& m, const Edge& e) -> std::optional<Point2> {
      const Location l = locate(m, q);
      bool overlap = l == Location::inside;
      if (l == Location::boundary) {
        for (const Edge& f : edges_of(q))
          if (on_segment(m, *f.a, *f.b) && orientation(*f.a, *f.b, *e.a) == 0 &&
              orientation(*f.a, *f.b, *e.b) == 0) {
            const Rational dot = (e.b->x - e.a->x) * (f.b->x - f.a->x) + (e.b->y - e.a->y) * (f.b->y - f.a->y);
            if (dot > 0) overlap = true;
          }
      }
      if (!overlap) return std::nullopt;
      if (auto w = detail::witness_near(m, a, b)) return w;
      throw Error(ErrorCode::internal, "interiors_overlap: boundary witness not found");
    });
  };
  if (auto w = piece_test(a, b)) return w;
  if (auto w = piece_test(b, a)) return w;
  return std::nullopt;
}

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

bool contains(const Polygon& a, const Polygon& b) {
  for (const Edge& f : edges_of(b))
    if (locate(*f.a, a) == Location::outside) return false;
  for (const Edge& e : edges_of(a))
    for (const Edge& f : edges_of(b))
      if (segments_cross_properly(*e.a, *e.b, *f.a, *f.b)) return false;
  if (for_each_piece(b, a, [&](const Point2& m, const Edge&) -> std::optional<Point2> {
        if (locate(m, a) == Location::outside) return m;
        return std::nullopt;
      }))
    return false;
  // ∂B ⊆ A now; a hole of A is either wholly inside int B (then B ⊄ A) or wholly outside it.
  for (const Ring& h : a.holes)
    if (locate(detail::interior_point(h), b) == Location::inside) return false;
  return true;
}

}  // namespace packoracle
