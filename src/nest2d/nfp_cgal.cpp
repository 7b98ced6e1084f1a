// The CGAL-heavy part of the NFP / IFP kernels (§1.2–1.3): reduced-convolution Minkowski sums over
// Epeck (exact FT = mpq_class = packoracle::Rational). Booleans and conversions are the shared ones
// (booleans_cgal.cpp, cgal_convert.hpp).
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <iterator>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/cgal_convert.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle::detail {

namespace {
using cgal::PolygonWithHoles;

// Exact closure part of CGAL's result, collinear vertices removed (cgal_convert.hpp conversions).
Polygon closure_part(const PolygonWithHoles& p) {
  if (p.is_unbounded()) throw Error(ErrorCode::internal, "minkowski_closure: unbounded result");
  Polygon out = cgal::from_cgal(p);
  drop_collinear(out);
  return out;
}
void drop_collinear_all(std::vector<Polygon>& ps) {
  for (Polygon& p : ps) drop_collinear(p);
}
}  // namespace

void drop_collinear(Polygon& p) {
  // a pinch vertex (CGAL's relatively simple rings: a ring passing twice through it, or a hole
  // touching the outer ring there) may look straight on one pass; dropping it would leave a vertex
  // on an edge of its own polygon (an invalid ring)
  std::vector<Point2> all = p.outer;
  for (const Ring& h : p.holes) all.insert(all.end(), h.begin(), h.end());
  std::sort(all.begin(), all.end(), lex_less);
  std::vector<Point2> pinches;
  for (size_t i = 0; i + 1 < all.size(); ++i)
    if (all[i] == all[i + 1] && (pinches.empty() || pinches.back() != all[i])) pinches.push_back(all[i]);
  auto drop = [&](Ring& r) {
    bool changed = true;
    while (changed && r.size() > 3) {
      changed = false;
      for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
        const size_t n = r.size();
        if (orientation(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) == 0 &&
            !std::binary_search(pinches.begin(), pinches.end(), r[i], lex_less)) {
          r.erase(r.begin() + static_cast<long>(i));
          changed = true;
          --i;
        }
      }
    }
  };
  drop(p.outer);
  for (Ring& h : p.holes) drop(h);
}

std::vector<Polygon> minkowski_closure(const std::vector<Polygon>& fixed, const Polygon& m) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  const PolygonWithHoles cm = cgal::to_cgal(m);  // validated: outer CCW, holes CW, as CGAL wants
  std::vector<PolygonWithHoles> sums;
  sums.reserve(fixed.size());
  for (const Polygon& f : fixed) sums.push_back(CGAL::minkowski_sum_2(cgal::to_cgal(f), cm));
  if (sums.size() == 1) return {closure_part(sums[0])};
  // booleans.hpp's union (Polygon_set_2 on segments): CGAL::join over a range goes through
  // polylines and crashed on two valid sums (one with touching holes; fresh seed 3888989406)
  std::vector<Polygon> parts;
  parts.reserve(sums.size());
  for (const PolygonWithHoles& p : sums) parts.push_back(cgal::from_cgal(p));
  return union_closure(parts);
}

// The regularized Booleans are booleans.hpp's (one copy, issue #14); only the collinear clean-up
// is NFP-specific.
std::vector<Polygon> union_closure(const std::vector<Polygon>& polys) {
  std::vector<Polygon> out = union_of(polys);
  drop_collinear_all(out);
  return out;
}

std::vector<Polygon> box_minus(const Box2& box, const std::vector<Polygon>& polys) {
  const Polygon b{{box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}, {}};
  std::vector<Polygon> out = difference({b}, polys);
  drop_collinear_all(out);
  return out;
}

}  // namespace packoracle::detail
