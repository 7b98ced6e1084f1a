// Shape validation and placement transforms (§1.1).
#include "packoracle/shape.hpp"

#include <algorithm>
#include <numeric>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/internal.hpp"

namespace packoracle {

Rational twice_signed_area(const Ring& r) {
  Rational s = 0;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = r[i];
    const Point2& b = r[(i + 1) % n];
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}

Rational area(const Polygon& p) {
  Rational s = abs(twice_signed_area(p.outer));
  for (const Ring& h : p.holes) s -= abs(twice_signed_area(h));
  return s / 2;
}

Box2 bounding_box(const Ring& r) {
  Box2 b{r.at(0), r.at(0)};
  for (const Point2& p : r) {
    if (p.x < b.min.x) b.min.x = p.x;
    if (p.y < b.min.y) b.min.y = p.y;
    if (p.x > b.max.x) b.max.x = p.x;
    if (p.y > b.max.y) b.max.y = p.y;
  }
  return b;
}
Box2 bounding_box(const Polygon& p) { return bounding_box(p.outer); }

namespace {

struct CleanRing {
  Ring ring;
  std::vector<long> source_index;  // index of each kept vertex in the ring as given
};

std::string point_text(const Point2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

CleanRing clean(const Ring& given) {
  CleanRing c;
  for (size_t i = 0; i < given.size(); ++i) {
    if (!c.ring.empty() && c.ring.back() == given[i]) continue;
    c.ring.push_back(given[i]);
    c.source_index.push_back(static_cast<long>(i));
  }
  while (c.ring.size() > 1 && c.ring.front() == c.ring.back()) {
    c.ring.pop_back();
    c.source_index.pop_back();
  }
  return c;
}

// Throws self_intersection naming the first offending vertex: two non-adjacent edges that meet,
// or two adjacent edges that fold back over each other.
void check_simple(const CleanRing& c, std::optional<long> item, const std::string& ring_name) {
  const Ring& r = c.ring;
  const size_t n = r.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto xmin = [&](size_t i) { return std::min(r[i].x, r[(i + 1) % n].x); };
  auto xmax = [&](size_t i) { return std::max(r[i].x, r[(i + 1) % n].x); };
  std::vector<Rational> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) lo[i] = xmin(i), hi[i] = xmax(i);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return lo[a] < lo[b] || (lo[a] == lo[b] && a < b); });
  struct Hit { size_t i, j; };
  std::optional<Hit> first;
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    for (size_t oj = oi + 1; oj < n && lo[order[oj]] <= hi[i]; ++oj) {
      size_t a = std::min(i, order[oj]), b = std::max(i, order[oj]);
      const Point2 &a0 = r[a], &a1 = r[(a + 1) % n], &b0 = r[b], &b1 = r[(b + 1) % n];
      bool bad;
      if (b == a + 1 || (a == 0 && b == n - 1)) {
        // adjacent: shared vertex s, other ends p and q; they fold back iff collinear and same side
        const Point2& s = (b == a + 1) ? a1 : a0;
        const Point2& p = (b == a + 1) ? a0 : a1;
        const Point2& q = (b == a + 1) ? b1 : b0;
        bad = orientation(p, s, q) == 0 && (p.x - s.x) * (q.x - s.x) + (p.y - s.y) * (q.y - s.y) > 0;
      } else {
        bad = segments_intersect(a0, a1, b0, b1);
      }
      if (bad && (!first || a < first->i || (a == first->i && b < first->j))) first = Hit{a, b};
    }
  }
  if (first) {
    const size_t a = first->i, b = first->j;
    throw Error(ErrorCode::self_intersection,
                ring_name + ": edge " + std::to_string(c.source_index[a]) + " " + point_text(r[a]) + "-" +
                    point_text(r[(a + 1) % n]) + " meets edge " + std::to_string(c.source_index[b]) + " " +
                    point_text(r[b]) + "-" + point_text(r[(b + 1) % n]),
                item, c.source_index[a]);
  }
}

Ring validated_ring(const Ring& given, std::optional<long> item, const std::string& ring_name, bool ccw) {
  CleanRing c = clean(given);
  if (c.ring.size() < 3)
    throw Error(ErrorCode::too_few_vertices,
                ring_name + " has " + std::to_string(c.ring.size()) + " distinct vertices (at least 3 needed)", item);
  const Rational a2 = twice_signed_area(c.ring);
  if (a2 == 0) throw Error(ErrorCode::zero_area, ring_name + " encloses zero area", item);
  check_simple(c, item, ring_name);
  if ((a2 > 0) != ccw) std::reverse(c.ring.begin(), c.ring.end());
  return std::move(c.ring);
}

bool rings_meet(const Ring& a, const Ring& b, size_t& va) {
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      if (segments_intersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) {
        va = i;
        return true;
      }
  return false;
}

}  // namespace

Polygon make_polygon(Ring outer, std::vector<Ring> holes, std::optional<long> item) {
  Polygon p;
  p.outer = validated_ring(outer, item, "outer ring", true);
  for (size_t h = 0; h < holes.size(); ++h) {
    const std::string name = "hole " + std::to_string(h);
    Ring ring = validated_ring(holes[h], item, name, false);
    size_t v = 0;
    if (rings_meet(ring, p.outer, v))
      throw Error(ErrorCode::hole_crossing, name + " touches or crosses the outer ring", item, static_cast<long>(v));
    if (locate(ring[0], p.outer) != Location::inside)
      throw Error(ErrorCode::hole_outside, name + " lies outside the outer ring", item, 0);
    for (size_t g = 0; g < p.holes.size(); ++g) {
      if (rings_meet(ring, p.holes[g], v))
        throw Error(ErrorCode::hole_crossing, name + " touches or crosses hole " + std::to_string(g), item,
                    static_cast<long>(v));
      if (locate(ring[0], p.holes[g]) == Location::inside || locate(p.holes[g][0], ring) == Location::inside)
        throw Error(ErrorCode::hole_crossing, name + " overlaps hole " + std::to_string(g), item, 0);
    }
    p.holes.push_back(std::move(ring));
  }
  return p;
}

namespace {
template <class F>
Polygon map_points(const Polygon& p, F f) {
  Polygon q;
  for (const Point2& v : p.outer) q.outer.push_back(f(v));
  for (const Ring& h : p.holes) {
    Ring r;
    for (const Point2& v : h) r.push_back(f(v));
    q.holes.push_back(std::move(r));
  }
  return q;
}
}  // namespace

Polygon translated(const Polygon& p, const Point2& t) {
  return map_points(p, [&](const Point2& v) { return Point2{v.x + t.x, v.y + t.y}; });
}

Polygon rotated_quarter_turns(const Polygon& p, int k) {
  k = ((k % 4) + 4) % 4;
  return map_points(p, [&](const Point2& v) {
    switch (k) {
      case 1: return Point2{-v.y, v.x};
      case 2: return Point2{-v.x, -v.y};
      case 3: return Point2{v.y, -v.x};
      default: return v;
    }
  });
}

Polygon rotated(const Polygon& p, const Rational& c, const Rational& s) {
  if (c * c + s * s != 1)
    throw Error(ErrorCode::invalid_argument, "rotation (" + to_string(c) + ", " + to_string(s) + ") is not a unit vector");
  return map_points(p, [&](const Point2& v) { return Point2{c * v.x - s * v.y, s * v.x + c * v.y}; });
}

Polygon reflected(const Polygon& p) {
  return map_points(p, [](const Point2& v) { return Point2{-v.x, -v.y}; });
}

}  // namespace packoracle

// ---- simple rings from weakly simple ones (issue #14, fresh-seed failure 275682422) ------------
namespace packoracle::detail {
namespace {
// The loops between consecutive visits of any vertex the ring visits more than once; zero-area
// loops (antennas) carry no area and are dropped.
void split_ring_at_repeats(Ring r, std::vector<Ring>& out) {
  std::vector<size_t> idx(r.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) {
    return lex_less(r[i], r[j]) || (r[i] == r[j] && i < j);
  });
  for (size_t k = 0; k + 1 < idx.size(); ++k) {
    if (r[idx[k]] != r[idx[k + 1]]) continue;
    const size_t i = idx[k], j = idx[k + 1];  // consecutive visits of one point
    Ring inner(r.begin() + i, r.begin() + j), rest(r.begin() + j, r.end());
    rest.insert(rest.end(), r.begin(), r.begin() + i);
    split_ring_at_repeats(std::move(inner), out);
    split_ring_at_repeats(std::move(rest), out);
    return;
  }
  if (r.size() >= 3 && sgn(twice_signed_area(r)) != 0) out.push_back(std::move(r));
}

bool visits_a_vertex_twice(const Ring& r) {
  std::vector<const Point2*> v;
  v.reserve(r.size());
  for (const Point2& q : r) v.push_back(&q);
  std::sort(v.begin(), v.end(), [](const Point2* a, const Point2* b) { return lex_less(*a, *b); });
  for (size_t k = 0; k + 1 < v.size(); ++k)
    if (*v[k] == *v[k + 1]) return true;
  return false;
}
}  // namespace

std::vector<Polygon> split_pinched(const Polygon& p) {
  // the common case (every Boolean result goes through here): nothing to cut, no area computed
  if (!visits_a_vertex_twice(p.outer) && std::none_of(p.holes.begin(), p.holes.end(), visits_a_vertex_twice))
    return {p};
  std::vector<Ring> loops;
  split_ring_at_repeats(p.outer, loops);
  for (const Ring& h : p.holes) split_ring_at_repeats(h, loops);
  std::vector<Polygon> faces;
  std::vector<Rational> areas;
  std::vector<Ring> holes;
  for (Ring& l : loops) {
    const Rational a = twice_signed_area(l);
    if (sgn(a) > 0) {
      faces.push_back(Polygon{std::move(l), {}});
      areas.push_back(a);
    } else {
      holes.push_back(std::move(l));
    }
  }
  // A hole belongs to the smallest outer loop around it; the midpoint of one of its edges is off
  // every other ring (a regular set has no two rings sharing an edge).
  for (Ring& h : holes) {
    const Point2 mid{(h[0].x + h[1].x) / 2, (h[0].y + h[1].y) / 2};
    size_t best = faces.size();
    for (size_t f = 0; f < faces.size(); ++f)
      if (locate(mid, faces[f].outer) != Location::outside && (best == faces.size() || areas[f] < areas[best])) best = f;
    if (best == faces.size()) throw Error(ErrorCode::internal, "split_pinched: a hole outside every outer ring");
    faces[best].holes.push_back(std::move(h));
  }
  return faces;
}

}  // namespace packoracle::detail
