#include "packoracle/region.hpp"

#include <algorithm>
#include <map>

#include "packoracle/predicates.hpp"

namespace packoracle {

bool contains_point(const Region& r, const Point2& p) {
  for (const Polygon& f : r.faces)
    if (locate(p, f) != Location::outside) return true;
  for (const Segment2& s : r.edges)
    if (on_segment(p, s.a, s.b)) return true;
  for (const Point2& q : r.points)
    if (q == p) return true;
  return false;
}

namespace {
// rotate a ring so that it starts at its bottom-left vertex (orientation kept)
void start_at_bottom_left(Ring& r) {
  auto it = std::min_element(r.begin(), r.end(), [](const Point2& a, const Point2& b) { return bottom_left_less(a, b); });
  std::rotate(r.begin(), it, r.end());
}
}  // namespace

namespace {
struct LineKey {  // canonical supporting line a·x + b·y = c, first non-zero of (a, b) equal to 1
  Rational a, b, c;
  bool operator<(const LineKey& o) const {
    if (a != o.a) return a < o.a;
    if (b != o.b) return b < o.b;
    return c < o.c;
  }
};
LineKey line_of(const Point2& p, const Point2& q) {
  Rational a = q.y - p.y, b = p.x - q.x;
  const Rational s = a != 0 ? a : b;
  a /= s;
  b /= s;
  return {a, b, a * p.x + b * p.y};
}
bool segment_less(const Segment2& a, const Segment2& b) { return lex_less(a.a, b.a) || (a.a == b.a && lex_less(a.b, b.b)); }
}  // namespace

std::vector<Segment2> merge_collinear(std::vector<Segment2> segs) {
  std::map<LineKey, std::vector<Segment2>> by_line;
  for (Segment2& s : segs) {
    if (s.a == s.b) continue;
    if (lex_less(s.b, s.a)) std::swap(s.a, s.b);
    by_line[line_of(s.a, s.b)].push_back(s);
  }
  std::vector<Segment2> out;
  for (auto& [key, list] : by_line) {
    std::sort(list.begin(), list.end(), segment_less);
    Segment2 cur = list[0];
    for (size_t i = 1; i < list.size(); ++i) {
      if (!lex_less(cur.b, list[i].a)) {  // touches or overlaps
        if (lex_less(cur.b, list[i].b)) cur.b = list[i].b;
      } else {
        out.push_back(cur);
        cur = list[i];
      }
    }
    out.push_back(cur);
  }
  std::sort(out.begin(), out.end(), segment_less);
  return out;
}

void canonicalize(Region& r) {
  for (Polygon& f : r.faces) {
    start_at_bottom_left(f.outer);
    for (Ring& h : f.holes) start_at_bottom_left(h);
    std::sort(f.holes.begin(), f.holes.end(), [](const Ring& a, const Ring& b) { return bottom_left_less(a[0], b[0]); });
  }
  std::sort(r.faces.begin(), r.faces.end(),
            [](const Polygon& a, const Polygon& b) { return bottom_left_less(a.outer[0], b.outer[0]); });
  for (Segment2& s : r.edges)
    if (lex_less(s.b, s.a)) std::swap(s.a, s.b);
  std::sort(r.edges.begin(), r.edges.end(), segment_less);
  std::sort(r.points.begin(), r.points.end(), lex_less);
  r.points.erase(std::unique(r.points.begin(), r.points.end()), r.points.end());
}

}  // namespace packoracle
