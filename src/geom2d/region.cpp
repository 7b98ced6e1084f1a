#include "packoracle/region.hpp"

#include <algorithm>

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
bool xy_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
// rotate a ring so that it starts at its bottom-left vertex (orientation kept)
void start_at_bottom_left(Ring& r) {
  auto it = std::min_element(r.begin(), r.end(), [](const Point2& a, const Point2& b) { return bottom_left_less(a, b); });
  std::rotate(r.begin(), it, r.end());
}
}  // namespace

void canonicalize(Region& r) {
  for (Polygon& f : r.faces) {
    start_at_bottom_left(f.outer);
    for (Ring& h : f.holes) start_at_bottom_left(h);
    std::sort(f.holes.begin(), f.holes.end(), [](const Ring& a, const Ring& b) { return bottom_left_less(a[0], b[0]); });
  }
  std::sort(r.faces.begin(), r.faces.end(),
            [](const Polygon& a, const Polygon& b) { return bottom_left_less(a.outer[0], b.outer[0]); });
  for (Segment2& s : r.edges)
    if (xy_less(s.b, s.a)) std::swap(s.a, s.b);
  std::sort(r.edges.begin(), r.edges.end(), [](const Segment2& a, const Segment2& b) {
    return xy_less(a.a, b.a) || (a.a == b.a && xy_less(a.b, b.b));
  });
  std::sort(r.points.begin(), r.points.end(), xy_less);
  r.points.erase(std::unique(r.points.begin(), r.points.end()), r.points.end());
}

}  // namespace packoracle
