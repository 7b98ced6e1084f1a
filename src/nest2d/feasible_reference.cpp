// Slow, independent reference for the closed feasible set F (§1.4, issue #2). It uses neither the
// NFP nor the IFP code: the arrangement of ALL contact segments (vertex of one shape against an
// edge of the other, for the sheet and every obstacle) is classified cell by cell with the direct
// predicates contains(S, B+p) and interiors_overlap(O_i, B+p) (src/geom2d/predicates.cpp).
// Every boundary point of F is a translation where B+p touches something, i.e. lies on one of those
// segments, so F is a union of cells (docs/feasible.md).
#include <algorithm>

#include "packoracle/arrangement.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/feasible_internal.hpp"

namespace packoracle {
namespace detail {

namespace {

std::vector<const Ring*> rings_of(const Polygon& p) {
  std::vector<const Ring*> r{&p.outer};
  for (const Ring& h : p.holes) r.push_back(&h);
  return r;
}

// Contact segments of A against B+p: {a − e_B} and {e_A − b} (the full convolution of A and −B).
void contact_segments(const Polygon& a, const Polygon& b, const Box2& box, std::vector<Segment2>& out) {
  auto keep = [&](const Point2& p, const Point2& q) {
    if (std::max(p.x, q.x) < box.min.x || std::min(p.x, q.x) > box.max.x || std::max(p.y, q.y) < box.min.y ||
        std::min(p.y, q.y) > box.max.y)
      return;
    out.push_back(lex_less(p, q) ? Segment2{p, q} : Segment2{q, p});
  };
  for (const Ring* ra : rings_of(a))
    for (const Ring* rb : rings_of(b)) {
      const size_t na = ra->size(), nb = rb->size();
      for (size_t i = 0; i < na; ++i)
        for (size_t j = 0; j < nb; ++j) {
          const Point2& va = (*ra)[i];
          const Point2 &b0 = (*rb)[j], &b1 = (*rb)[(j + 1) % nb];
          keep({va.x - b0.x, va.y - b0.y}, {va.x - b1.x, va.y - b1.y});
          const Point2 &a0 = (*ra)[i], &a1 = (*ra)[(i + 1) % na];
          const Point2& vb = (*rb)[j];
          keep({a0.x - vb.x, a0.y - vb.y}, {a1.x - vb.x, a1.y - vb.y});
        }
    }
}

Region reference_core(const Polygon& sheet, const std::vector<Polygon>& obstacles, const Polygon& m) {
  // F ⊆ {p : bbox(M)+p ⊆ bbox(S)}
  const Box2 sb = bounding_box(sheet), mb = bounding_box(m);
  const Box2 box{{sb.min.x - mb.min.x, sb.min.y - mb.min.y}, {sb.max.x - mb.max.x, sb.max.y - mb.max.y}};
  if (box.max.x < box.min.x || box.max.y < box.min.y) return {};
  std::vector<Segment2> segs;
  contact_segments(sheet, m, box, segs);
  for (const Polygon& o : obstacles) contact_segments(o, m, box, segs);
  std::sort(segs.begin(), segs.end(), [](const Segment2& s, const Segment2& t) {
    return lex_less(s.a, t.a) || (s.a == t.a && lex_less(s.b, t.b));
  });
  segs.erase(std::unique(segs.begin(), segs.end(),
                         [](const Segment2& s, const Segment2& t) { return s.a == t.a && s.b == t.b; }),
             segs.end());
  auto member = [&](const Point2& p) {
    if (p.x < box.min.x || p.x > box.max.x || p.y < box.min.y || p.y > box.max.y) return false;
    const Polygon mp = translated(m, p);
    if (!contains(sheet, mp)) return false;
    for (const Polygon& o : obstacles)
      if (interiors_overlap(o, mp)) return false;
    return true;
  };
  Region r = classify_arrangement(segs, member);
  finish_region(r);
  return r;
}



}  // namespace

// B ⊕ P = B ∪ ⋃_{edges e of B} (e ⊕ P) for convex P ∋ 0: a point x = b + u (b ∈ B, u ∈ P) outside
// B has its segment from b leave B at some q ∈ e, and x = q + (1−t)u ∈ e ⊕ P.
Polygon grown_by_polygon_reference(const Polygon& moving, const Polygon& p) {
  std::vector<Polygon> parts{moving};
  for (const Ring* r : rings_of(moving))
    for (size_t i = 0; i < r->size(); ++i) {
      const Point2 &a = (*r)[i], &b = (*r)[(i + 1) % r->size()];
      std::vector<Point2> pts;
      for (const Point2& v : p.outer) {
        pts.push_back({a.x + v.x, a.y + v.y});
        pts.push_back({b.x + v.x, b.y + v.y});
      }
      parts.push_back(make_polygon(convex_hull(pts), {}));
    }
  std::vector<Polygon> u = union_of(parts);
  if (u.size() != 1) throw Error(ErrorCode::internal, "feasible_reference: B ⊕ P is not one polygon");
  return u[0];
}

Polygon grown_by_octagon_reference(const Polygon& moving, const Rational& sigma) {
  return grown_by_polygon_reference(moving, clearance_octagon(sigma));
}

}  // namespace detail

FeasibleResult feasible_set_reference(const FeasibleProblem& problem) {
  if (problem.clearance < 0) throw Error(ErrorCode::invalid_argument, "clearance must be >= 0");
  if (problem.clearance > 0)
    return detail::clearance_feasible(
        problem, [&](const Polygon& g) { return detail::reference_core(problem.sheet, problem.obstacles, g); },
        detail::grown_by_polygon_reference);
  FeasibleResult r;
  r.feasible = detail::reference_core(problem.sheet, problem.obstacles, problem.moving);
  detail::assign_bottom_left(r);
  return r;
}

}  // namespace packoracle
