// Exact 2D predicates (§1.1–1.2). Orientation uses a semi-static floating-point filter and falls
// back to GMP whenever the filter cannot certify the sign (geogram/Shewchuk style).
#include "packoracle/predicates.hpp"

#include <algorithm>
#include <cmath>

#include "packoracle/error.hpp"
#include "src/geom2d/internal.hpp"

namespace packoracle {

namespace {
constexpr double kUnit = 1.1102230246251565e-16;  // 2^-53

// |x̃ − x| ≤ 2u|x| for mpq_get_d (truncation); return x̃ and its error bound.
inline double approx(const Rational& v, double& err) {
  double d = v.get_d();
  err = 2 * kUnit * std::fabs(d) + 1e-300;
  return d;
}
}  // namespace

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  double eax, eay, ebx, eby, ecx, ecy;
  const double ax = approx(a.x, eax), ay = approx(a.y, eay), bx = approx(b.x, ebx),
               by = approx(b.y, eby), cx = approx(c.x, ecx), cy = approx(c.y, ecy);
  const double d1 = bx - ax, d2 = cy - ay, d3 = by - ay, d4 = cx - ax;
  // error of each difference: input errors plus one rounding
  const double e1 = eax + ebx + kUnit * std::fabs(d1), e2 = eay + ecy + kUnit * std::fabs(d2),
               e3 = eay + eby + kUnit * std::fabs(d3), e4 = eax + ecx + kUnit * std::fabs(d4);
  const double p1 = d1 * d2, p2 = d3 * d4, det = p1 - p2;
  const double bound = (std::fabs(d1) * e2 + std::fabs(d2) * e1 + e1 * e2 + kUnit * std::fabs(p1) +
                        std::fabs(d3) * e4 + std::fabs(d4) * e3 + e3 * e4 + kUnit * std::fabs(p2) +
                        kUnit * std::fabs(det)) * 1.0001 + 1e-290;
  if (std::isfinite(det) && std::isfinite(bound)) {
    if (det > bound) return 1;
    if (det < -bound) return -1;
  }
  const Rational exact = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(exact);
}

bool on_segment(const Point2& p, const Point2& s0, const Point2& s1) {
  if (orientation(s0, s1, p) != 0) return false;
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

std::optional<Point2> nudge_inside_both(const Point2& base, const Rational& vx, const Rational& vy,
                                        const Polygon& a, const Polygon& b) {
  Rational t(1, 2);
  for (int k = 0; k < 2000; ++k, t /= 2) {
    Point2 c{base.x + t * vx, base.y + t * vy};
    if (locate(c, a) == Location::inside && locate(c, b) == Location::inside) return c;
  }
  return std::nullopt;
}

Point2 interior_point(const Ring& ring) {
  // A point strictly inside the ring: nudge from an edge midpoint to the interior side.
  const int orient = sgn(twice_signed_area(ring));
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
    Rational nx = -(b.y - a.y) * orient, ny = (b.x - a.x) * orient;
    Rational t(1, 2);
    for (int k = 0; k < 2000; ++k, t /= 2) {
      Point2 c{m.x + t * nx, m.y + t * ny};
      if (locate(c, ring) == Location::inside) return c;
    }
  }
  throw Error(ErrorCode::internal, "interior_point: no interior point found");
}

}  // namespace detail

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
        // direction into the left side of both edges (both interiors are on the left)
        const Rational ex = e.b->x - e.a->x, ey = e.b->y - e.a->y;
        const Rational fx = f.b->x - f.a->x, fy = f.b->y - f.a->y;
        const int s = sgn(ex * fy - ey * fx);
        if (auto w = detail::nudge_inside_both(x, (fx - ex) * s, (fy - ey) * s, a, b)) return w;
        throw Error(ErrorCode::internal, "interiors_overlap: crossing witness not found");
      }
  // 2. boundary pieces of one polygon inside the other, or shared edges with interiors on the same side
  auto piece_test = [&](const Polygon& p, const Polygon& q) {
    return for_each_piece(p, q, [&](const Point2& m, const Edge& e) -> std::optional<Point2> {
      const Location l = locate(m, q);
      const Rational nx = -(e.b->y - e.a->y), ny = e.b->x - e.a->x;  // left normal: into p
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
      if (auto w = detail::nudge_inside_both(m, nx, ny, a, b)) return w;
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
  std::sort(pts.begin(), pts.end(), [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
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
