// Regularized Booleans (CGAL General_polygon_set_2, Epeck). Used for reported areas and the
// regularized fast path of the feasible set (§1.4); never for a verdict on lower-dimensional sets.
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>

#include "packoracle/booleans.hpp"
#include "src/geom2d/cgal_convert.hpp"
#include "src/geom2d/internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

using cgal::PolygonWithHoles;
using PolygonSet = CGAL::Polygon_set_2<cgal::Kernel>;

namespace {

std::vector<Polygon> to_polygons(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<Polygon> out;
  out.reserve(parts.size());
  // canonical start: bottom-left vertex of each ring
  auto canon = [](Ring& r) {
    std::rotate(r.begin(), std::min_element(r.begin(), r.end(), [](const Point2& a, const Point2& b) {
      return bottom_left_less(a, b);
    }), r.end());
  };
  for (const auto& p : parts)
    for (Polygon& q : detail::split_pinched(cgal::from_cgal(p))) {  // CGAL's outer ring may pinch
      canon(q.outer);
      for (Ring& h : q.holes) canon(h);
      std::sort(q.holes.begin(), q.holes.end(), [](const Ring& a, const Ring& b) { return bottom_left_less(a[0], b[0]); });
      out.push_back(std::move(q));
    }
  std::sort(out.begin(), out.end(), [](const Polygon& a, const Polygon& b) { return bottom_left_less(a.outer[0], b.outer[0]); });
  return out;
}

PolygonSet to_set(const std::vector<Polygon>& parts) {
  PolygonSet set;
  if (parts.empty()) return set;
  std::vector<PolygonWithHoles> pw;
  pw.reserve(parts.size());
  for (const Polygon& p : parts) pw.push_back(cgal::to_cgal(p));
  set.join(pw.begin(), pw.end());
  return set;
}

Rational set_area(const PolygonSet& set) {
  Rational a = 0;
  for (const Polygon& p : to_polygons(set)) a += area(p);
  return a;
}

}  // namespace

std::vector<Polygon> intersection(const Polygon& a, const Polygon& b) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  PolygonSet s(cgal::to_cgal(a));
  s.intersection(cgal::to_cgal(b));
  return to_polygons(s);
}

std::vector<Polygon> union_of(const std::vector<Polygon>& parts) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  return to_polygons(to_set(parts));
}

std::vector<Polygon> difference(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  PolygonSet s = to_set(a);
  if (!b.empty()) s.difference(to_set(b));
  return to_polygons(s);
}

Rational intersection_area(const Polygon& a, const Polygon& b) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  PolygonSet s(cgal::to_cgal(a));
  s.intersection(cgal::to_cgal(b));
  return set_area(s);
}

Rational union_area(const std::vector<Polygon>& parts) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  return set_area(to_set(parts));
}

Rational total_area(const std::vector<Polygon>& parts) {
  Rational a = 0;
  for (const Polygon& p : parts) a += area(p);
  return a;
}

}  // namespace packoracle
