// Private: conversions between packoracle's exact types and CGAL Epeck types. Include only from
// *_cgal.cpp translation units (design card: CGAL stays behind the public API).
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <type_traits>

#include "packoracle/shape.hpp"

namespace packoracle::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Polygon2 = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

static_assert(std::is_same<CGAL::Exact_rational, Rational>::value,
              "CGAL::Exact_rational must be mpq_class (CGAL_USE_GMPXX)");

inline FT to_ft(const Rational& x) { return FT(x); }
inline Rational to_rational(const FT& x) { return CGAL::exact(x); }
inline Point to_cgal(const Point2& p) { return Point(to_ft(p.x), to_ft(p.y)); }
inline Point2 from_cgal(const Point& p) { return {to_rational(p.x()), to_rational(p.y())}; }

inline Polygon2 to_cgal(const Ring& r) {
  Polygon2 out;
  for (const Point2& p : r) out.push_back(to_cgal(p));
  return out;
}
inline PolygonWithHoles to_cgal(const Polygon& p) {
  PolygonWithHoles out(to_cgal(p.outer));
  for (const Ring& h : p.holes) out.add_hole(to_cgal(h));
  return out;
}
inline Ring from_cgal(const Polygon2& poly, bool ccw) {
  Ring r;
  for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it) r.push_back(from_cgal(*it));
  const bool is_ccw = sgn(twice_signed_area(r)) > 0;
  if (is_ccw != ccw) std::reverse(r.begin(), r.end());
  return r;
}
// Outer CCW, holes CW (packoracle's convention: interior on the left of every directed edge).
inline Polygon from_cgal(const PolygonWithHoles& p) {
  Polygon out;
  out.outer = from_cgal(p.outer_boundary(), true);
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(from_cgal(*h, false));
  return out;
}

}  // namespace packoracle::cgal
