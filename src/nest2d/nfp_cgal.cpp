// The CGAL-heavy part of the NFP / IFP kernels (§1.2–1.3): reduced-convolution Minkowski sums and
// regularized Booleans over Epeck (exact FT = mpq_class = packoracle::Rational).
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <iterator>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"

namespace packoracle::detail {

namespace {
using K = CGAL::Epeck;
using CPoint = K::Point_2;
using CPoly = CGAL::Polygon_2<K>;
using CPwh = CGAL::Polygon_with_holes_2<K>;

CPoly to_cgal(const Ring& r) {
  CPoly p;
  for (const Point2& v : r) p.push_back(CPoint(K::FT(v.x), K::FT(v.y)));
  return p;
}
CPwh to_cgal(const Polygon& p) {
  CPoly outer = to_cgal(p.outer);
  if (outer.orientation() != CGAL::COUNTERCLOCKWISE) outer.reverse_orientation();
  CPwh out(outer);
  for (const Ring& h : p.holes) {
    CPoly hole = to_cgal(h);
    if (hole.orientation() != CGAL::CLOCKWISE) hole.reverse_orientation();
    out.add_hole(hole);
  }
  return out;
}
Ring from_cgal(const CPoly& p, bool ccw) {
  Ring r;
  r.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it)
    r.push_back({CGAL::exact(it->x()), CGAL::exact(it->y())});
  drop_collinear(r);
  if ((sgn(twice_signed_area(r)) > 0) != ccw) std::reverse(r.begin(), r.end());
  return r;
}
Polygon from_cgal(const CPwh& p) {
  if (p.is_unbounded()) throw Error(ErrorCode::internal, "minkowski_closure: unbounded result");
  Polygon out;
  out.outer = from_cgal(p.outer_boundary(), true);
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(from_cgal(*h, false));
  return out;
}
}  // namespace

void drop_collinear(Ring& r) {
  bool changed = true;
  while (changed && r.size() > 3) {
    changed = false;
    for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
      const size_t n = r.size();
      if (orientation(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) == 0) {
        r.erase(r.begin() + static_cast<long>(i));
        changed = true;
        --i;
      }
    }
  }
}

std::vector<Polygon> minkowski_closure(const std::vector<Polygon>& fixed, const Polygon& m) {
  const CPwh cm = to_cgal(m);
  std::vector<CPwh> sums;
  sums.reserve(fixed.size());
  for (const Polygon& f : fixed) sums.push_back(CGAL::minkowski_sum_2(to_cgal(f), cm));
  std::vector<CPwh> joined;
  if (sums.size() == 1) {
    joined = std::move(sums);
  } else if (!sums.empty()) {
    CGAL::join(sums.begin(), sums.end(), std::back_inserter(joined));
  }
  std::vector<Polygon> out;
  for (const CPwh& p : joined) out.push_back(from_cgal(p));
  return out;
}

std::vector<Polygon> union_closure(const std::vector<Polygon>& polys) {
  std::vector<CPwh> cp;
  for (const Polygon& p : polys) cp.push_back(to_cgal(p));
  std::vector<CPwh> joined;
  if (!cp.empty()) CGAL::join(cp.begin(), cp.end(), std::back_inserter(joined));
  std::vector<Polygon> out;
  for (const CPwh& p : joined) out.push_back(from_cgal(p));
  return out;
}

std::vector<Polygon> box_minus(const Box2& box, const std::vector<Polygon>& polys) {
  CPoly b;
  b.push_back(CPoint(K::FT(box.min.x), K::FT(box.min.y)));
  b.push_back(CPoint(K::FT(box.max.x), K::FT(box.min.y)));
  b.push_back(CPoint(K::FT(box.max.x), K::FT(box.max.y)));
  b.push_back(CPoint(K::FT(box.min.x), K::FT(box.max.y)));
  CGAL::General_polygon_set_2<CGAL::Gps_segment_traits_2<K>> set;
  set.insert(CPwh(b));
  std::vector<CPwh> cp;
  for (const Polygon& p : polys) cp.push_back(to_cgal(p));
  if (!cp.empty()) {
    CGAL::General_polygon_set_2<CGAL::Gps_segment_traits_2<K>> sub;
    sub.join(cp.begin(), cp.end());
    set.difference(sub);
  }
  std::vector<CPwh> res;
  set.polygons_with_holes(std::back_inserter(res));
  std::vector<Polygon> out;
  for (const CPwh& p : res) out.push_back(from_cgal(p));
  return out;
}

}  // namespace packoracle::detail
