// Shape validation and placement transforms (§1.1).
#include "packoracle/shape.hpp"

#include <algorithm>
#include <numeric>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/core/filtered_kernel.hpp"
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

// Drops repeated consecutive vertices and a closing copy of the first, in place (the ring is moved
// in: no vertex copy, issue #12 goal B).
CleanRing clean(Ring given) {
  CleanRing c;
  c.source_index.reserve(given.size());
  size_t k = 0;  // vertices kept so far, in given[0, k)
  for (size_t i = 0; i < given.size(); ++i) {
    if (k > 0 && given[k - 1] == given[i]) continue;
    if (k != i) given[k] = std::move(given[i]);
    c.source_index.push_back(static_cast<long>(i));
    ++k;
  }
  given.resize(k);
  while (given.size() > 1 && given.front() == given.back()) {
    given.pop_back();
    c.source_index.pop_back();
  }
  c.ring = std::move(given);
  return c;
}

// The validation is filtered (issue #12 goal B; docs/certify2d.md §4): every sign comes from the
// one filtered kernel (src/core/filtered_kernel.hpp) where its bound proves it, else exactly.

// sign of twice_signed_area(r): the fk image of the shoelace sum (docs/filtered_kernel.md §8).
int area_sign(const Ring& r, const std::vector<fk::FPoint>& f) {
  const size_t n = r.size();
  fk::FNum s{0, 0};
  for (size_t i = 0; i < n; ++i) {
    const fk::FPoint &a = f[i], &b = f[(i + 1) % n];
    s = fk::add(s, fk::sub(fk::mul({a.x, a.ex}, {b.y, b.ey}), fk::mul({a.y, a.ey}, {b.x, b.ex})));
  }
  const int g = fk::sign(s);
  return g != fk::kUnknown ? g : sgn(twice_signed_area(r));
}

// check_simple's test of edges a < b: adjacent edges fold back (collinear, same side of the shared
// vertex); others meet as closed segments. A certified nonzero orientation (adjacent) or both ends
// of one edge certified on one side of the other's line (others) answers "no"; else exact.
bool edges_bad(const Ring& r, const std::vector<fk::FPoint>& f, size_t a, size_t b) {
  const size_t n = r.size(), a1 = (a + 1) % n, b1 = (b + 1) % n;
  if (b == a + 1 || (a == 0 && b == n - 1)) {
    const size_t s = (b == a + 1) ? a1 : a, p = (b == a + 1) ? a : a1, q = (b == a + 1) ? b1 : b;
    const int o = fk::orient(f[p], f[s], f[q]);
    if (o == 1 || o == -1) return false;
    const Point2 &ps = r[p], &ss = r[s], &qs = r[q];
    return orientation(ps, ss, qs) == 0 && (ps.x - ss.x) * (qs.x - ss.x) + (ps.y - ss.y) * (qs.y - ss.y) > 0;
  }
  const int o1 = fk::orient(f[a], f[a1], f[b]), o2 = fk::orient(f[a], f[a1], f[b1]);
  if (o1 != fk::kUnknown && o1 == o2) return false;
  const int o3 = fk::orient(f[b], f[b1], f[a]), o4 = fk::orient(f[b], f[b1], f[a1]);
  if (o3 != fk::kUnknown && o3 == o4) return false;
  return segments_intersect(r[a], r[a1], r[b], r[b1]);
}

// Throws self_intersection naming the first offending vertex: two non-adjacent edges that meet,
// or two adjacent edges that fold back over each other. Sweep over the edges' outward fk boxes:
// edges that meet have meeting exact boxes, so meeting outward boxes; every bad pair is tested and
// the first (a, then b) is the one the exact sweep found.
void check_simple(const CleanRing& c, const std::vector<fk::FPoint>& f, std::optional<long> item,
                  const std::string& ring_name) {
  const Ring& r = c.ring;
  const size_t n = r.size();
  std::vector<fk::FBox> box(n);
  for (size_t i = 0; i < n; ++i) box[i] = fk::box(f[i], f[(i + 1) % n]);
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return box[a].x0 < box[b].x0 || (box[a].x0 == box[b].x0 && a < b); });
  struct Hit { size_t i, j; };
  std::optional<Hit> first;
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    for (size_t oj = oi + 1; oj < n && box[order[oj]].x0 <= box[i].x1; ++oj) {
      if (!fk::meet(box[i], box[order[oj]])) continue;
      const size_t a = std::min(i, order[oj]), b = std::max(i, order[oj]);
      if (first && (a > first->i || (a == first->i && b > first->j))) continue;  // cannot be first
      if (edges_bad(r, f, a, b)) first = Hit{a, b};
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

Ring validated_ring(Ring given, std::optional<long> item, const std::string& ring_name, bool ccw) {
  CleanRing c = clean(std::move(given));
  if (c.ring.size() < 3)
    throw Error(ErrorCode::too_few_vertices,
                ring_name + " has " + std::to_string(c.ring.size()) + " distinct vertices (at least 3 needed)", item);
  std::vector<fk::FPoint> f(c.ring.size());
  for (size_t i = 0; i < c.ring.size(); ++i) f[i] = fk::approx(c.ring[i]);
  const int a2 = area_sign(c.ring, f);
  if (a2 == 0) throw Error(ErrorCode::zero_area, ring_name + " encloses zero area", item);
  check_simple(c, f, item, ring_name);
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
  p.outer = validated_ring(std::move(outer), item, "outer ring", true);
  for (size_t h = 0; h < holes.size(); ++h) {
    const std::string name = "hole " + std::to_string(h);
    Ring ring = validated_ring(std::move(holes[h]), item, name, false);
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
