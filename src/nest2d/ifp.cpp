// Inner-fit polygon (§1.3, issue #2 kernel 2; design in docs/nfp_ifp.md §4–5).
//   IFP(S,B) = {p : B+p ⊆ S} = Q \ O(E,B), E = cl(frame \ S) (frame ring with S's outer ring as a
//   hole, plus S's holes as islands), Q a box just larger than the bounding-box range of p.
//   Faces = Q \ int(closure) (regular), lower-dimensional parts = cracks of NFP(E,B).
#include <algorithm>

#include "packoracle/arrangement.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

namespace {

Ring box_ring(const Point2& lo, const Point2& hi) {
  return {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
}

// The bounding box range {p : bbox(B)+p ⊆ bbox(S)} as a Region (box, segment, point or empty).
Region box_range(const Box2& s, const Box2& b) {
  Region r;
  const Point2 lo{s.min.x - b.min.x, s.min.y - b.min.y}, hi{s.max.x - b.max.x, s.max.y - b.max.y};
  if (lo.x > hi.x || lo.y > hi.y) return r;
  if (lo.x < hi.x && lo.y < hi.y)
    r.faces.push_back(Polygon{box_ring(lo, hi), {}});
  else if (lo == hi)
    r.points.push_back(lo);
  else
    r.edges.push_back({lo, hi});
  return r;
}

// S is its own bounding box (no holes, area equal to the box's)
bool is_box(const Polygon& s) {
  if (!s.holes.empty()) return false;
  const Box2 b = bounding_box(s);
  return area(s) == (b.max.x - b.min.x) * (b.max.y - b.min.y);
}

// Every vertex of r places B inside S. On a box sheet B+p ⊆ S ⟺ bbox(B)+p ⊆ S (exact comparisons,
// no translated copy: the per-step cost of the rectangle fast path, issue #8 "Benchmarks").
void verify(const Region& r, const Polygon& sheet, const Polygon& moving, const char* what, bool sheet_is_box) {
  const Box2 sb = bounding_box(sheet), bb = bounding_box(moving);
  auto inside = [&](const Point2& p) {
    if (sheet_is_box)
      return sb.min.x <= bb.min.x + p.x && bb.max.x + p.x <= sb.max.x && sb.min.y <= bb.min.y + p.y && bb.max.y + p.y <= sb.max.y;
    return contains(sheet, translated(moving, p));
  };
  auto check = [&](const Point2& p) {
    if (!inside(p))
      throw Error(ErrorCode::internal, std::string(what) + ": vertex (" + to_string(p.x) + ", " + to_string(p.y) +
                                           ") of the result does not place the part inside the sheet");
  };
  for (const Polygon& f : r.faces) {
    for (const Point2& v : f.outer) check(v);
    for (const Ring& h : f.holes)
      for (const Point2& v : h) check(v);
  }
  for (const Segment2& s : r.edges) {
    check(s.a);
    check(s.b);
  }
  for (const Point2& p : r.points) check(p);
}

// E = cl(frame \ S): the frame ring with S's outer ring as a hole, plus S's holes as islands. The
// frame margin exceeds B's size + 1, so for p in the box Q of ifp_generic the part stays strictly
// inside the frame and "B+p ⊄ S" ⟺ "int(B+p) meets int E" (docs/nfp_ifp.md §4).
std::vector<Polygon> complement_in_frame(const Polygon& sheet, const Box2& bb) {
  const Box2 sb = bounding_box(sheet);
  const Rational margin = std::max(bb.max.x - bb.min.x, bb.max.y - bb.min.y) + 2;
  const Point2 flo{sb.min.x - margin, sb.min.y - margin}, fhi{sb.max.x + margin, sb.max.y + margin};
  std::vector<Polygon> e;
  Ring hole = sheet.outer;
  std::reverse(hole.begin(), hole.end());
  e.push_back(Polygon{box_ring(flo, fhi), {hole}});
  for (const Ring& h : sheet.holes) {
    Ring island = h;
    std::reverse(island.begin(), island.end());
    e.push_back(Polygon{island, {}});
  }
  return e;
}

// Q: the bounding-box range {p : bbox(B)+p ⊆ bbox(S)} enlarged by 1 on every side; Q \ P ⊆ O, so
// Q \ O = IFP and ∂Q ⊆ int(closure).
Box2 range_box(const Box2& sb, const Box2& bb) {
  return {{sb.min.x - bb.min.x - 1, sb.min.y - bb.min.y - 1}, {sb.max.x - bb.max.x + 1, sb.max.y - bb.max.y + 1}};
}

bool too_big(const Box2& sb, const Box2& bb) {
  return bb.max.x - bb.min.x > sb.max.x - sb.min.x || bb.max.y - bb.min.y > sb.max.y - sb.min.y;
}

// strict convex hull of B's outer ring (Andrew's monotone chain)
Ring hull_vertices(const Polygon& moving) { return convex_hull(moving.outer); }

}  // namespace

namespace detail {

Region ifp_generic(const Polygon& sheet, const Polygon& moving) {
  const Box2 sb = bounding_box(sheet), bb = bounding_box(moving);
  Region out;
  if (too_big(sb, bb)) return out;
  const std::vector<Polygon> e = complement_in_frame(sheet, bb);
  const Box2 q = range_box(sb, bb);
  const Nfp n = nfp_of_set(e, moving, nullptr, &q);  // cracks of NFP(E,B) lie in P ⊆ Q
  out.faces = box_minus(q, n.closure);
  out.edges = n.crack_edges;
  out.points = n.crack_points;
  canonicalize(out);
  return out;
}

}  // namespace detail

Region ifp(const Polygon& sheet, const Polygon& moving) {
  const bool box = is_box(sheet);
  Region r = box ? box_range(bounding_box(sheet), bounding_box(moving)) : detail::ifp_generic(sheet, moving);
  canonicalize(r);
  verify(r, sheet, moving, "ifp", box);
  return r;
}

// ∩_{v ∈ hull vertices of B} (S − v) (§1.3, the approximation of fast packers), closed, with its
// lower-dimensional parts: = Q \ O_h with O_h = ∪_v (int E − v), whose closure is ∪_v (E − v)
// (CGAL join) and whose cracks are recovered from the boundaries of the E − v exactly as for the
// NFP (recover_cracks; docs/nfp_ifp.md §5).
Region ifp_hull(const Polygon& sheet, const Polygon& moving) {
  const Box2 sb = bounding_box(sheet), bb = bounding_box(moving);
  Region r;
  if (is_box(sheet)) {
    r = box_range(sb, bb);  // the hull has B's bounding box
  } else if (!too_big(sb, bb)) {
    const Ring hull = hull_vertices(moving);
    const std::vector<Polygon> e = complement_in_frame(sheet, bb);
    std::vector<Polygon> moved;
    std::vector<Segment2> segs;
    for (const Point2& v : hull)
      for (const Polygon& ei : e) {
        limits::checkpoint();  // issue #13: per-input budget
        moved.push_back(translated(ei, {-v.x, -v.y}));
        append_boundary_segments(moved.back(), segs);
      }
    Nfp n;
    n.closure = detail::union_closure(moved);
    const Box2 q = range_box(sb, bb);
    detail::recover_cracks(
        n, std::move(segs),
        [&](const Point2& p) {
          for (const Point2& v : hull)
            if (locate(Point2{p.x + v.x, p.y + v.y}, sheet) == Location::outside) return true;
          return false;
        },
        nullptr, &q);
    r.faces = detail::box_minus(q, n.closure);
    r.edges = n.crack_edges;
    r.points = n.crack_points;
  }
  canonicalize(r);
  return r;
}

namespace detail {

Region ifp_hull_reference(const Polygon& sheet, const Polygon& moving) {
  // the arrangement of the boundaries of all S − v, member(p) = every p + v in the closed sheet
  const Ring hull = hull_vertices(moving);
  std::vector<Segment2> segs;
  for (const Point2& v : hull) append_boundary_segments(translated(sheet, {-v.x, -v.y}), segs);
  Region r = classify_arrangement(segs, [&](const Point2& p) {
    for (const Point2& v : hull)
      if (locate(Point2{p.x + v.x, p.y + v.y}, sheet) == Location::outside) return false;
    return true;
  });
  canonicalize(r);
  return r;
}

}  // namespace detail

}  // namespace packoracle
