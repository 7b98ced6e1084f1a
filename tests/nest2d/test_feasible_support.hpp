// Helpers for the feasible-set tests (§1.4–1.5): exact region comparison and printing.
#pragma once
#include <sstream>
#include <string>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "packoracle/region.hpp"
#include "tests/nest2d/region_compare.hpp"
#include "tests/test_support.hpp"

namespace packoracle::test {

inline std::string str(const Point2& p) { return "(" + to_string(p.x) + "," + to_string(p.y) + ")"; }

inline std::string str(const Region& r) {
  std::ostringstream o;
  o << "faces:";
  for (const Polygon& f : r.faces) {
    o << " [";
    for (const Point2& p : f.outer) o << str(p);
    for (const Ring& h : f.holes) {
      o << " hole ";
      for (const Point2& p : h) o << str(p);
    }
    o << "]";
  }
  o << " edges:";
  for (const Segment2& s : r.edges) o << " " << str(s.a) << "-" << str(s.b);
  o << " points:";
  for (const Point2& p : r.points) o << " " << str(p);
  return o.str();
}

inline Polygon poly(std::initializer_list<std::pair<long, long>> pts, std::vector<Ring> holes = {}) {
  Ring r;
  for (auto [x, y] : pts) r.push_back(P(x, y));
  return make_polygon(r, holes);
}
inline Ring rect_ring(long x0, long y0, long x1, long y1) { return {P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)}; }

// The direct σ = 0 membership test (no NFP): B+p ⊆ S and no interior overlap with any obstacle.
inline bool direct_member(const FeasibleProblem& pr, const Point2& p) {
  const Polygon bp = translated(pr.moving, p);
  if (!contains(pr.sheet, bp)) return false;
  for (const Polygon& o : pr.obstacles)
    if (interiors_overlap(o, bp)) return false;
  return true;
}

}  // namespace packoracle::test
