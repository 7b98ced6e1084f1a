// Slow independent reference for the NFP (§1.2, issue #2 "prove it equal to the slow exact one"):
// the arrangement of ALL convolution segments (no reduction) plus a frame box; every cell is
// classified by the direct test interiors_overlap(A, B+p). X = frame \ O is closed, so
// classify_arrangement describes it exactly: closure = frame \ faces(X) (regularized), cracks =
// the lower-dimensional parts of X (they lie in int(closure), docs/nfp_ifp.md §3).
#include "packoracle/arrangement.hpp"
#include "packoracle/predicates.hpp"
#include "packoracle/region.hpp"
#include "src/nest2d/nest_internal.hpp"

namespace packoracle {
namespace detail {

Nfp nfp_of_set_reference(const std::vector<Polygon>& fixed, const Polygon& moving) {
  const Polygon m = reflected(moving);
  std::vector<Segment2> segs;
  for (const Polygon& f : fixed) convolution_segments(f, m, false, segs);
  Box2 frame{segs.at(0).a, segs.at(0).a};
  for (const Segment2& s : segs)
    for (const Point2* q : {&s.a, &s.b}) {
      if (q->x < frame.min.x) frame.min.x = q->x;
      if (q->y < frame.min.y) frame.min.y = q->y;
      if (q->x > frame.max.x) frame.max.x = q->x;
      if (q->y > frame.max.y) frame.max.y = q->y;
    }
  frame.min.x -= 1;
  frame.min.y -= 1;
  frame.max.x += 1;
  frame.max.y += 1;
  const Point2 c00 = frame.min, c11 = frame.max, c10{frame.max.x, frame.min.y}, c01{frame.min.x, frame.max.y};
  segs.push_back({c00, c10});
  segs.push_back({c10, c11});
  segs.push_back({c11, c01});
  segs.push_back({c01, c00});
  const Region x = classify_arrangement(segs, [&](const Point2& p) {
    if (p.x < frame.min.x || p.x > frame.max.x || p.y < frame.min.y || p.y > frame.max.y) return false;
    return !overlaps_any(fixed, moving, p);
  });
  Nfp out;
  out.closure = box_minus(frame, x.faces);
  out.crack_edges = x.edges;
  out.crack_points = x.points;
  normalize_cracks(out.crack_edges, out.crack_points);
  return out;
}

}  // namespace detail

Nfp nfp_reference(const Polygon& fixed, const Polygon& moving) {
  Nfp n = detail::nfp_of_set_reference({fixed}, moving);
  Region r{std::move(n.closure), {}, {}};
  canonicalize(r);
  n.closure = std::move(r.faces);
  return n;
}

}  // namespace packoracle
