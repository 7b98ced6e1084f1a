// `diff nfp` / `diff ifp` kernel (issue #8): exact closed-set differences between a fast packer's
// NFP / IFP and the exact one, with lower-dimensional parts and re-verified witnesses (docs/diff.md).
// Number model: exact rationals; no JSON here (src/io/diff_json.cpp writes DiffResult).
#include <algorithm>
#include <functional>

#include "packoracle/booleans.hpp"
#include "packoracle/diff2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/internal.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "src/nest2d/nest_internal.hpp"

namespace packoracle::diff2d {

namespace {

using Member = std::function<bool(const Point2&)>;

bool in_faces(const std::vector<Polygon>& faces, const Point2& p, bool closed) {
  for (const Polygon& f : faces) {
    const Location l = locate(p, f);
    if (l == Location::inside || (closed && l == Location::boundary)) return true;
  }
  return false;
}

bool on_lower_dim(const std::vector<Segment2>& edges, const std::vector<Point2>& points, const Point2& p) {
  for (const Segment2& s : edges)
    if (on_segment(p, s.a, s.b)) return true;
  return std::find(points.begin(), points.end(), p) != points.end();
}

void append_edges(const std::vector<Polygon>& faces, std::vector<Segment2>& out) {
  for (const Polygon& f : faces) {
    auto ring = [&](const Ring& r) {
      for (size_t i = 0; i < r.size(); ++i) out.push_back({r[i], r[(i + 1) % r.size()]});
    };
    ring(f.outer);
    for (const Ring& h : f.holes) ring(h);
  }
}

// An isolated point must be a cut point of the piece decomposition: a short horizontal segment
// from it. Extra segments never add output (their pieces off the real boundaries lie in an open
// face of the arrangement, which is inside the faces or outside the set).
void append_point_markers(const std::vector<Point2>& pts, std::vector<Segment2>& out) {
  for (const Point2& p : pts) out.push_back({p, Point2{p.x + 1, p.y}});
}

// A point of the set inside one of its faces: on the mid lines between consecutive vertex y's, at
// 2^k + 1 evenly spaced positions of each interior interval (the set differs from the open face
// only on finitely many segments, which a line meets in finitely many points or along itself).
std::optional<Point2> face_witness(const std::vector<Polygon>& faces, const Member& in_set) {
  for (int tries = 1; tries <= 64; tries *= 4)
    for (const Polygon& f : faces) {
      const std::vector<Rational> ys = detail::vertex_ys(f);
      for (size_t k = 0; k + 1 < ys.size(); ++k) {
        const Rational y = (ys[k] + ys[k + 1]) / 2;
        const std::vector<Rational> xs = detail::crossings_at(f, y);
        for (size_t i = 0; i + 1 < xs.size(); i += 2)
          for (int j = 1; j <= tries; ++j) {
            const Point2 p{xs[i] + (xs[i + 1] - xs[i]) * j / (tries + 1), y};
            if (in_set(p)) return p;
          }
      }
    }
  return std::nullopt;
}

std::optional<Point2> lower_dim_witness(const Region& r, const Member& in_set) {
  for (const Point2& p : r.points)
    if (in_set(p)) return p;
  for (const Segment2& s : r.edges)
    for (int n = 2; n <= 64; n *= 2)
      for (int j = 1; j < n; j += 2) {
        const Point2 p{s.a.x + (s.b.x - s.a.x) * j / n, s.a.y + (s.b.y - s.a.y) * j / n};
        if (in_set(p)) return p;
      }
  return std::nullopt;
}

// The closure of a set S as a Region: faces = cl(int S) (given), plus the lower-dimensional parts
// of S outside those faces, found on the `raw` segments (which must carry every boundary of the
// cell decomposition S is a union of) by the crack recovery of the NFP kernel with the open set
// "not in S, or in the closed faces".
DiffPart closure_part(std::vector<Polygon> faces, std::vector<Segment2> raw, const Member& in_set) {
  Nfp tmp;
  tmp.closure = faces;
  detail::recover_cracks(
      tmp, std::move(raw), [&](const Point2& p) { return !in_set(p) || in_faces(tmp.closure, p, true); });
  DiffPart part;
  part.region.faces = std::move(faces);
  part.region.edges = std::move(tmp.crack_edges);
  part.region.points = std::move(tmp.crack_points);
  detail::finish_region(part.region);
  part.area = total_area(part.region.faces);
  if (part.region.empty()) return part;
  part.witness = face_witness(part.region.faces, in_set);
  if (!part.witness) part.witness = lower_dim_witness(part.region, in_set);
  if (!part.witness) throw Error(ErrorCode::internal, "diff: no witness point found in a non-empty difference");
  return part;
}

// The lost lower-dimensional placements: exact edges / points (in the truth set T) on which the
// candidate set C does not hold, as closed pieces (cut at every raw segment).
void lost_parts(const std::vector<Segment2>& edges, const std::vector<Point2>& points, std::vector<Segment2> raw,
                const Member& lost_here, DiffResult& out) {
  if (edges.empty() && points.empty()) return;
  Nfp tmp;  // closure empty: every piece is classified
  for (const Segment2& e : edges) raw.push_back(e);
  append_point_markers(points, raw);
  auto on_exact = [&](const Point2& p) { return on_lower_dim(edges, points, p); };
  detail::recover_cracks(tmp, std::move(raw), [&](const Point2& p) { return !(on_exact(p) && lost_here(p)); });
  out.lost_edges = std::move(tmp.crack_edges);
  out.lost_points = std::move(tmp.crack_points);
}

std::vector<Segment2> all_raw(const std::vector<Polygon>& truth_faces, const std::vector<Segment2>& truth_edges,
                              const std::vector<Point2>& truth_points, const Candidate& c) {
  std::vector<Segment2> raw;
  append_edges(truth_faces, raw);
  append_edges(c.faces, raw);
  raw.insert(raw.end(), truth_edges.begin(), truth_edges.end());
  raw.insert(raw.end(), c.edges.begin(), c.edges.end());
  append_point_markers(truth_points, raw);
  append_point_markers(c.points, raw);
  return raw;
}

void finish(DiffResult& r) {
  r.equal = r.false_free.region.empty() && r.false_blocked.region.empty();
  r.lost_edges = merge_collinear(r.lost_edges);
  std::sort(r.lost_points.begin(), r.lost_points.end(), lex_less);
}

}  // namespace

Candidate candidate_of(const Nfp& n) { return Candidate{n.closure, n.crack_edges, n.crack_points}; }
Candidate candidate_of(const Region& r) { return Candidate{r.faces, r.edges, r.points}; }

DiffResult diff_nfp(const Polygon& fixed, const Polygon& moving, const Candidate& candidate, Interpretation interp) {
  return diff_nfp(fixed, moving, nfp(fixed, moving), candidate, interp);
}

DiffResult diff_nfp(const Polygon& fixed, const Polygon& moving, const Nfp& exact, const Candidate& candidate,
                    Interpretation interp) {
  const std::vector<Polygon>& cf = candidate.faces;
  const bool closed = interp == Interpretation::closed;
  auto in_o = [&](const Point2& p) { return in_overlap_locus(exact, p); };
  auto in_x = [&](const Point2& p) {
    return in_faces(cf, p, closed) && !on_lower_dim(candidate.edges, candidate.points, p);
  };
  const std::vector<Segment2> raw = all_raw(exact.closure, exact.crack_edges, exact.crack_points, candidate);
  DiffResult r;
  r.interpretation = interp;
  r.false_free = closure_part(difference(exact.closure, cf), raw, [&](const Point2& p) { return in_o(p) && !in_x(p); });
  r.false_blocked = closure_part(difference(cf, exact.closure), raw, [&](const Point2& p) { return in_x(p) && !in_o(p); });
  lost_parts(exact.crack_edges, exact.crack_points, raw, in_x, r);
  // independent re-verification at the posed shapes (direct predicates, §1.1)
  if (r.false_free.witness) {
    r.false_free.evidence = interiors_overlap(fixed, translated(moving, *r.false_free.witness));
    if (!r.false_free.evidence || in_x(*r.false_free.witness))
      throw Error(ErrorCode::internal, "diff nfp: false-free witness failed re-verification");
  }
  if (r.false_blocked.witness &&
      (interiors_overlap(fixed, translated(moving, *r.false_blocked.witness)) || !in_x(*r.false_blocked.witness)))
    throw Error(ErrorCode::internal, "diff nfp: false-blocked witness failed re-verification");
  finish(r);
  return r;
}

DiffResult diff_ifp(const Polygon& sheet, const Polygon& moving, const Candidate& candidate, Interpretation interp) {
  return diff_ifp(sheet, moving, ifp(sheet, moving), candidate, interp);
}

DiffResult diff_ifp(const Polygon& sheet, const Polygon& moving, const Region& exact, const Candidate& candidate,
                    Interpretation interp) {
  const std::vector<Polygon>& cf = candidate.faces;
  const bool closed = interp == Interpretation::closed;
  auto in_i = [&](const Point2& p) { return contains_point(exact, p); };
  auto in_y = [&](const Point2& p) {
    return in_faces(cf, p, closed) || on_lower_dim(candidate.edges, candidate.points, p);
  };
  const std::vector<Segment2> raw = all_raw(exact.faces, exact.edges, exact.points, candidate);
  DiffResult r;
  r.interpretation = interp;
  r.false_free = closure_part(difference(cf, exact.faces), raw, [&](const Point2& p) { return in_y(p) && !in_i(p); });
  r.false_blocked = closure_part(difference(exact.faces, cf), raw, [&](const Point2& p) { return in_i(p) && !in_y(p); });
  lost_parts(exact.edges, exact.points, raw, [&](const Point2& p) { return !in_y(p); }, r);
  if (r.false_free.witness) {
    const Polygon posed = translated(moving, *r.false_free.witness);
    // evidence: a point of B+w strictly outside S (in the positive-area part of (B+w) \ S)
    r.false_free.evidence = face_witness(difference({posed}, {sheet}), [&](const Point2& q) {
      return locate(q, posed) == Location::inside && locate(q, sheet) == Location::outside;
    });
    if (contains(sheet, posed) || !r.false_free.evidence || in_i(*r.false_free.witness))
      throw Error(ErrorCode::internal, "diff ifp: false-free witness failed re-verification");
  }
  if (r.false_blocked.witness &&
      (!contains(sheet, translated(moving, *r.false_blocked.witness)) || in_y(*r.false_blocked.witness)))
    throw Error(ErrorCode::internal, "diff ifp: false-blocked witness failed re-verification");
  finish(r);
  return r;
}

}  // namespace packoracle::diff2d

namespace packoracle::diff2d {

namespace {

// s ⊕ [−t, t]²: the convex hull of the 8 shifted endpoints.
Polygon sausage(const Segment2& s, const Rational& t) {
  std::vector<Point2> pts;
  for (const Point2& e : {s.a, s.b})
    for (int dx = -1; dx <= 1; dx += 2)
      for (int dy = -1; dy <= 1; dy += 2) pts.push_back({e.x + dx * t, e.y + dy * t});
  return make_polygon(convex_hull(pts), {});
}

}  // namespace

std::optional<Point2> outside_neighbourhood(const Region& region, const std::vector<Segment2>& segments,
                                            const Rational& tol) {
  if (region.empty()) return std::nullopt;
  if (tol <= 0) throw Error(ErrorCode::invalid_argument, "tolerance must be > 0");
  std::vector<Polygon> parts;
  for (const Segment2& s : segments) parts.push_back(sausage(s, tol));
  const std::vector<Polygon> n = union_of(parts);
  auto outside = [&](const Point2& p) { return !in_faces(n, p, true); };
  if (auto w = face_witness(difference(region.faces, n), outside)) return w;
  std::vector<Segment2> nb;
  append_edges(n, nb);
  for (const Segment2& e : region.edges) {
    std::vector<Point2> cuts{e.a, e.b};
    for (const Segment2& f : nb) {
      if (segments_cross_properly(e.a, e.b, f.a, f.b)) cuts.push_back(detail::proper_crossing_point(e.a, e.b, f.a, f.b));
      for (const Point2& q : {f.a, f.b})
        if (on_segment(q, e.a, e.b)) cuts.push_back(q);
    }
    const bool use_x = e.a.x != e.b.x;
    std::sort(cuts.begin(), cuts.end(), [&](const Point2& p, const Point2& q) { return use_x ? p.x < q.x : p.y < q.y; });
    for (size_t i = 0; i < cuts.size(); ++i) {
      if (outside(cuts[i])) return cuts[i];
      if (i + 1 < cuts.size()) {
        const Point2 m{(cuts[i].x + cuts[i + 1].x) / 2, (cuts[i].y + cuts[i + 1].y) / 2};
        if (outside(m)) return m;
      }
    }
  }
  for (const Point2& p : region.points)
    if (outside(p)) return p;
  return std::nullopt;
}

}  // namespace packoracle::diff2d
