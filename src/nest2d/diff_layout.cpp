// `diff layout` kernel (issue #8 item 4): a fast packer's placement sequence replayed against the
// exact closed feasible set F and its bottom-left point (§1.4–1.5). Number model: exact rationals.
#include "packoracle/booleans.hpp"
#include "packoracle/diff2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"

namespace packoracle::diff2d {

namespace {

int local_dimension(const Region& f, const Point2& p) {
  for (const Polygon& face : f.faces)
    if (locate(p, face) != Location::outside) return 2;
  for (const Segment2& s : f.edges)
    if (on_segment(p, s.a, s.b)) return 1;
  for (const Point2& q : f.points)
    if (q == p) return 0;
  return -1;
}

// exact squared distance from p to the closed set f (p not in f: the nearest point is on a face
// boundary, an edge or a point)
std::optional<Rational> distance2_to(const Region& f, const Point2& p) {
  std::optional<Rational> best;
  auto take = [&](const Rational& d) {
    if (!best || d < *best) best = d;
  };
  for (const Polygon& face : f.faces) {
    auto ring = [&](const Ring& r) {
      for (size_t i = 0; i < r.size(); ++i) take(squared_distance(p, r[i], r[(i + 1) % r.size()]));
    };
    ring(face.outer);
    for (const Ring& h : face.holes) ring(h);
  }
  for (const Segment2& s : f.edges) take(squared_distance(p, s.a, s.b));
  for (const Point2& q : f.points) take((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y));
  return best;
}

}  // namespace

LayoutDiff diff_layout(const Polygon& sheet, const std::vector<Polygon>& placed) {
  LayoutDiff out;
  out.sheet_area = area(sheet);
  std::vector<Polygon> exact_obstacles;
  for (size_t k = 0; k < placed.size(); ++k) {
    const Polygon& pk = placed[k];
    const Box2 b = bounding_box(pk);
    LayoutStep st;
    st.position = b.min;
    const Polygon moving = translated(pk, Point2{-b.min.x, -b.min.y});
    FeasibleProblem pr{sheet, std::vector<Polygon>(placed.begin(), placed.begin() + k), moving, 0};
    const FeasibleResult f = feasible_set(pr);
    st.position_dimension = local_dimension(f.feasible, st.position);
    st.in_feasible = st.position_dimension >= 0;
    st.outside_sheet = !contains(sheet, pk);
    for (size_t j = 0; j < k; ++j)
      if (interiors_overlap(placed[j], pk)) {
        st.overlaps.push_back(j);
        st.overlap_area += intersection_area(placed[j], pk);
      }
    if (st.in_feasible != (!st.outside_sheet && st.overlaps.empty()))
      throw Error(ErrorCode::internal, "diff layout: F membership disagrees with the direct checks at step " + std::to_string(k));
    if (!st.in_feasible) st.distance2 = distance2_to(f.feasible, st.position);
    st.bottom_left = f.bottom_left;
    st.bottom_left_dimension = f.dimension;
    if (f.bottom_left) {
      st.is_bottom_left = *f.bottom_left == st.position;
      st.displacement = Point2{st.position.x - f.bottom_left->x, st.position.y - f.bottom_left->y};
    }
    st.feasible = f.feasible;
    out.steps_outside_f += !st.in_feasible;
    out.steps_not_bottom_left += !st.is_bottom_left;
    out.steps.push_back(std::move(st));
    // the exact rule on the same sequence
    FeasibleProblem ex{sheet, exact_obstacles, moving, 0};
    const FeasibleResult fe = feasible_set(ex);
    out.exact_positions.push_back(fe.bottom_left);
    if (fe.bottom_left) {
      exact_obstacles.push_back(translated(moving, *fe.bottom_left));
      out.exact_placed_area += area(moving);
    }
  }
  out.layout_area = union_area(placed);
  return out;
}

}  // namespace packoracle::diff2d
