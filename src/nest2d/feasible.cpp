// Closed feasible set F (§1.4), fast path: the regularized 2D part by Booleans plus an exact
// recovery of the lower-dimensional parts (issue #2). Plain C++ over the public kernels
// (nfp, in_overlap_locus, ifp, difference): no CGAL in this translation unit.
//
// σ = 0: F = A \ ∪_i O_i with A = IFP(S,B) (closed, with its segments and points) and
// O_i = int(C_i) minus cracks, C_i = closure of NFP(O_i,B).
//  1. R = cl(int A \ ∪ C_i) = difference(faces(A), {C_i}) ⊆ F, and int F ⊆ R, so L = F \ R has
//     empty interior (docs/feasible.md, "the lower-dimensional part").
//  2. Every point of L lies on an IFP edge or point, on a crack, on a collinear overlap of two
//     closure boundaries (closures touching along a seam) or of a closure boundary with ∂faces(A),
//     or is an intersection point of two such boundaries (a pocket, a vertex contact). These are
//     the only candidates; everything else is pruned.
//  3. Each candidate segment is split at every point where a closure edge, crack, ∂A edge, IFP
//     edge or point meets it. ∂R, ∂A, ∂C_i and the cracks all lie on those segments, so F and R
//     are constant on every open piece: one exact membership test at its midpoint decides it.
// σ > 0: B is replaced by B ⊕ P, P ⊇ disk(σ) a rational octagon (conservative, exact = false),
// and every output vertex is verified exactly against the true clearance σ. An empty result is
// refined or proven by finer polygons, else undecided (clearance_feasible, issue #14 item 4).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/core/filtered_kernel.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {
namespace detail {

namespace {

thread_local FeasibleStats g_stats;
// phase timer for FeasibleStats (informational only; never feeds a decision)
struct Phase {
  std::chrono::steady_clock::time_point t = std::chrono::steady_clock::now();
  double lap() {
    const auto n = std::chrono::steady_clock::now();
    const double d = std::chrono::duration<double, std::milli>(n - t).count();
    t = n;
    return d;
  }
};

// ---- floating boxes, used only to prune: the kernel's outward-rounded boxes (issue #14) ---------
using DBox = fk::FBox;
// Filtered orientation: the one filtered kernel (src/core/filtered_kernel.hpp, issue #14).
using DPt = fk::FPoint;
inline DPt to_d(const Point2& p) { return fk::approx(p); }
inline int orient(const Point2& a, const Point2& b, const Point2& c, const DPt& da, const DPt& db, const DPt& dc) {
  return fk::orientation(a, b, c, da, db, dc);
}
inline DBox dbox(const Point2& a, const Point2& b) { return fk::box(a, b); }
inline DBox dbox(const Box2& b) { return fk::box(b.min, b.max); }
inline bool dmeet(const DBox& a, const DBox& b) { return fk::meet(a, b); }

// ---- exact boxes ---------------------------------------------------------------------------------
void grow(Box2& b, const Point2& p, bool& first) {
  if (first) {
    b.min = b.max = p;
    first = false;
    return;
  }
  if (p.x < b.min.x) b.min.x = p.x;
  if (p.y < b.min.y) b.min.y = p.y;
  if (p.x > b.max.x) b.max.x = p.x;
  if (p.y > b.max.y) b.max.y = p.y;
}
Box2 region_box(const Region& r) {
  Box2 b;
  bool first = true;
  for (const Polygon& f : r.faces)
    for (const Point2& p : f.outer) grow(b, p, first);
  for (const Segment2& s : r.edges) {
    grow(b, s.a, first);
    grow(b, s.b, first);
  }
  for (const Point2& p : r.points) grow(b, p, first);
  return b;
}
Box2 polygons_box(const std::vector<Polygon>& ps) {
  Box2 b;
  bool first = true;
  for (const Polygon& f : ps)
    for (const Point2& p : f.outer) grow(b, p, first);
  return b;
}
inline bool in_closed_box(const Box2& b, const Point2& p) {
  return b.min.x <= p.x && p.x <= b.max.x && b.min.y <= p.y && p.y <= b.max.y;
}
inline bool in_open_box(const Box2& b, const Point2& p) {
  return b.min.x < p.x && p.x < b.max.x && b.min.y < p.y && p.y < b.max.y;
}

// ---- exact segment intersection ------------------------------------------------------------------
inline const Rational& key(const Point2& p, bool ux) { return ux ? p.x : p.y; }

// 0: disjoint; 1: one common point, written to p; 3: the same, a proper crossing (interior to both
// segments); 2: a collinear overlap [p, q]. The caller has
// already checked that the (outward-rounded) boxes meet; da..dd are the double images of a..d.
int intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d, const DPt& da, const DPt& db,
              const DPt& dc, const DPt& dd, Point2& p, Point2& q) {
  const int o1 = orient(a, b, c, da, db, dc), o2 = orient(a, b, d, da, db, dd);
  if (o1 * o2 > 0) return 0;
  if (o1 == 0 && o2 == 0) {  // collinear: overlap of the parameter intervals
    const bool ux = a.x != b.x;
    const Point2 *a0 = &a, *a1 = &b, *c0 = &c, *c1 = &d;
    if (key(*a1, ux) < key(*a0, ux)) std::swap(a0, a1);
    if (key(*c1, ux) < key(*c0, ux)) std::swap(c0, c1);
    const Point2& lo = key(*a0, ux) >= key(*c0, ux) ? *a0 : *c0;
    const Point2& hi = key(*a1, ux) <= key(*c1, ux) ? *a1 : *c1;
    const int s = cmp(key(lo, ux), key(hi, ux));
    if (s > 0) return 0;
    p = lo;
    if (s == 0) return 1;
    q = hi;
    return 2;
  }
  const int o3 = orient(c, d, a, dc, dd, da), o4 = orient(c, d, b, dc, dd, db);
  if (o3 * o4 > 0) return 0;
  if (o1 == 0) p = c;
  else if (o2 == 0) p = d;
  else if (o3 == 0) p = a;
  else if (o4 == 0) p = b;
  else {  // proper crossing: a + t(b − a) on the line cd
    const Rational ux = b.x - a.x, uy = b.y - a.y, vx = d.x - c.x, vy = d.y - c.y;
    const Rational t = ((c.x - a.x) * vy - (c.y - a.y) * vx) / (ux * vy - uy * vx);
    p = Point2{a.x + t * ux, a.y + t * uy};
    return 3;
  }
  return 1;
}

template <class F>
void for_each_ring_edge(const Polygon& p, F f) {
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
}

enum class Kind { closure_edge, crack_edge, face_edge, ifp_edge };
struct BSeg {
  const Point2 *a, *b;  // into the closures, cracks and A, alive during feasible_combine
  int group;
  Kind kind;
  DBox box;
  DPt da, db;
};

}  // namespace

// The NFPs of the obstacles whose open overlap locus can meet A: O(O,M) ⊆ int(bbox(O) ⊕ −bbox(M)).
std::vector<Nfp> relevant_nfps(const Region& a, const std::vector<Polygon>& obstacles, const Polygon& m) {
  std::vector<Nfp> nfps;
  if (a.empty()) return nfps;
  const Box2 abox = region_box(a), mb = bounding_box(m);
  for (const Polygon& o : obstacles) {
    const Box2 ob = bounding_box(o);
    const Box2 nb{{ob.min.x - mb.max.x, ob.min.y - mb.max.y}, {ob.max.x - mb.min.x, ob.max.y - mb.min.y}};
    if (nb.min.x < abox.max.x && abox.min.x < nb.max.x && nb.min.y < abox.max.y && abox.min.y < nb.max.y)
      nfps.push_back(nfp(o, m));
  }
  return nfps;
}

Region feasible_combine(const Region& a, const std::vector<Nfp>& nfps, bool lower_dim) {
  FeasibleStats st;
  Region out;
  if (a.empty()) {
    g_stats = st;
    return out;
  }
  const Box2 abox = region_box(a);
  std::vector<Box2> nboxes;
  std::vector<DBox> ndboxes;
  for (const Nfp& n : nfps) {
    nboxes.push_back(polygons_box(n.closure));
    ndboxes.push_back(dbox(nboxes.back()));
  }
  st.obstacles_used = nfps.size();
  std::vector<Polygon> closures;
  for (const Nfp& n : nfps)
    for (const Polygon& c : n.closure) closures.push_back(c);

  // 1. the regularized part R (the whole answer of the regularized peer)
  Phase clock;
  if (!a.faces.empty()) out.faces = closures.empty() ? a.faces : difference(a.faces, closures);
  st.ms_difference = clock.lap();
  if (!lower_dim) {
    finish_region(out);
    g_stats = st;
    return out;
  }

  std::vector<Box2> rboxes;
  std::vector<DBox> rdboxes;
  for (const Polygon& f : out.faces) {
    rboxes.push_back(bounding_box(f));
    rdboxes.push_back(dbox(rboxes.back()));
  }
  // the double boxes only skip work (they contain the exact boxes); every decision is exact
  auto in_r = [&](const Point2& p) {
    const DBox pb = fk::box(p);
    for (size_t i = 0; i < out.faces.size(); ++i)
      if (dmeet(rdboxes[i], pb) && in_closed_box(rboxes[i], p) && locate(p, out.faces[i]) != Location::outside)
        return true;
    return false;
  };
  auto member = [&](const Point2& p) {  // p ∈ F: p ∈ A and p in no open overlap locus
    ++st.member_calls;
    if (!in_closed_box(abox, p) || !contains_point(a, p)) return false;
    const DBox pb = fk::box(p);
    for (size_t j = 0; j < nfps.size(); ++j)
      if (dmeet(ndboxes[j], pb) && in_open_box(nboxes[j], p) && in_overlap_locus(nfps[j], p)) return false;
    return true;
  };

  // 2. boundary segments inside the box of A, tagged by owner
  const DBox adb = dbox(abox);
  std::vector<BSeg> bs;
  int group = 0;
  auto add = [&](const Point2& p, const Point2& q, Kind k) {
    const DBox d = dbox(p, q);
    if (dmeet(d, adb)) bs.push_back({&p, &q, group, k, d, to_d(p), to_d(q)});
  };
  for (const Polygon& c : closures) {
    for_each_ring_edge(c, [&](const Point2& p, const Point2& q) { add(p, q, Kind::closure_edge); });
    ++group;
  }
  std::vector<Point2> split_points;  // isolated points where F may differ from its neighbours
  for (const Nfp& n : nfps) {
    for (const Segment2& s : n.crack_edges) add(s.a, s.b, Kind::crack_edge);
    for (const Point2& p : n.crack_points)
      if (in_closed_box(abox, p)) split_points.push_back(p);
    ++group;
  }
  for (const Polygon& f : a.faces) {
    for_each_ring_edge(f, [&](const Point2& p, const Point2& q) { add(p, q, Kind::face_edge); });
    ++group;
  }
  for (const Segment2& s : a.edges) {
    add(s.a, s.b, Kind::ifp_edge);
    ++group;
  }
  for (const Point2& p : a.points) split_points.push_back(p);
  st.boundary_segments = bs.size();
  st.ms_segments = clock.lap();

  std::vector<Segment2> cand;
  std::vector<Point2> cpts = split_points;
  for (const BSeg& s : bs)
    if (s.kind == Kind::crack_edge || s.kind == Kind::ifp_edge) cand.push_back({*s.a, *s.b});
  // Seams and contact points between closure edges (different polygons) and ∂A edges. A seam
  // carries L only where the free sides face away from each other (docs/feasible.md): two closure
  // edges with their interiors on OPPOSITE sides, or a closure edge and a ∂A edge with their
  // interiors on the SAME side (every interior is left of its directed edge). The other overlaps
  // bound R, or their points lie on one of the kept seams.
  std::vector<size_t> order(bs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return bs[i].box.x0 < bs[j].box.x0; });
  Point2 hp, hq;
  std::vector<Point2> crossings;  // proper crossings of two closure edges
  for (size_t oi = 0; oi < order.size(); ++oi) {
    limits::checkpoint();  // issue #13: per-input budget
    const BSeg& s = bs[order[oi]];
    if (s.kind != Kind::closure_edge && s.kind != Kind::face_edge) continue;
    for (size_t oj = oi + 1; oj < order.size() && bs[order[oj]].box.x0 <= s.box.x1; ++oj) {
      const BSeg& t = bs[order[oj]];
      if (t.group == s.group) continue;
      if (t.kind != Kind::closure_edge && t.kind != Kind::face_edge) continue;
      if (s.kind == Kind::face_edge && t.kind == Kind::face_edge) continue;
      if (!dmeet(s.box, t.box)) continue;
      const int h = intersect(*s.a, *s.b, *t.a, *t.b, s.da, s.db, t.da, t.db, hp, hq);
      if (h == 3 && s.kind == Kind::closure_edge && t.kind == Kind::closure_edge) {
        crossings.push_back(hp);
      } else if (h == 1 || h == 3) {
        cpts.push_back(hp);
      } else if (h == 2) {
        const Rational dot = (s.b->x - s.a->x) * (t.b->x - t.a->x) + (s.b->y - s.a->y) * (t.b->y - t.a->y);
        const bool both_closures = s.kind == Kind::closure_edge && t.kind == Kind::closure_edge;
        if (both_closures ? dot < 0 : dot > 0) cand.push_back({hp, hq});
      }
    }
  }
  cand = merge_collinear(cand);
  st.candidate_segments = cand.size();
  st.ms_sweep = clock.lap();

  // 3. split every candidate segment at all boundary contacts; classify the pieces
  std::vector<Segment2> kept;
  std::vector<Point2> cuts;
  for (const Segment2& s : cand) {
    limits::checkpoint();  // issue #13: per-input budget
    const DBox sd = dbox(s.a, s.b);
    const DPt sa = to_d(s.a), sb = to_d(s.b);
    const bool ux = s.a.x != s.b.x;
    cuts.assign({s.a, s.b});
    for (const BSeg& t : bs) {
      if (!dmeet(sd, t.box)) continue;
      const int h = intersect(s.a, s.b, *t.a, *t.b, sa, sb, t.da, t.db, hp, hq);
      if (h >= 1) cuts.push_back(hp);
      if (h == 2) cuts.push_back(hq);
    }
    for (const Point2& q : split_points)
      if (on_segment(q, s.a, s.b)) cuts.push_back(q);
    std::sort(cuts.begin(), cuts.end(), [&](const Point2& p, const Point2& q) { return key(p, ux) < key(q, ux); });
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<char> piece_kept(cuts.size() > 0 ? cuts.size() - 1 : 0, 0);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const Point2 mid{(cuts[i].x + cuts[i + 1].x) / 2, (cuts[i].y + cuts[i + 1].y) / 2};
      if (member(mid) && !in_r(mid)) {
        piece_kept[i] = 1;
        kept.push_back({cuts[i], cuts[i + 1]});
      }
    }
    // a cut point matters only when neither neighbouring piece is kept
    for (size_t i = 0; i < cuts.size(); ++i) {
      const bool left = i > 0 && piece_kept[i - 1], right = i + 1 < cuts.size() && piece_kept[i];
      if (!left && !right) cpts.push_back(cuts[i]);
    }
  }
  st.ms_split = clock.lap();
  std::sort(cpts.begin(), cpts.end(), lex_less);
  cpts.erase(std::unique(cpts.begin(), cpts.end()), cpts.end());
  // A proper crossing of two closure edges through which nothing else passes is not an isolated
  // point of L: locally C_j, C_k are two transversal half-planes, and the quadrant outside both is
  // free (then p ∈ R) or covered by a closure, a ∂A edge or an IFP part through p, which would
  // have recorded another hit at p (docs/feasible.md).
  std::sort(crossings.begin(), crossings.end(), lex_less);
  {
    std::vector<Point2> keep;
    for (size_t i = 0; i < crossings.size();) {
      size_t j = i + 1;
      while (j < crossings.size() && crossings[j] == crossings[i]) ++j;
      if (j - i > 1 || std::binary_search(cpts.begin(), cpts.end(), crossings[i], lex_less)) keep.push_back(crossings[i]);
      i = j;
    }
    const size_t n = cpts.size();
    cpts.insert(cpts.end(), keep.begin(), keep.end());
    std::inplace_merge(cpts.begin(), cpts.begin() + n, cpts.end(), lex_less);
    cpts.erase(std::unique(cpts.begin(), cpts.end()), cpts.end());
  }
  st.candidate_points = cpts.size();
  out.edges = merge_collinear(kept);
  for (const Point2& p : cpts) {
    if (!in_closed_box(abox, p)) continue;
    bool on_edge = false;
    for (const Segment2& e : out.edges)
      if (on_segment(p, e.a, e.b)) {
        on_edge = true;
        break;
      }
    if (!on_edge && member(p) && !in_r(p)) out.points.push_back(p);
  }
  st.ms_points = clock.lap();
  finish_region(out);
  st.ms_finish = clock.lap();
  g_stats = st;
  return out;
}

namespace {

Region feasible_core(const Polygon& sheet, const std::vector<Polygon>& obstacles, const Polygon& m, bool lower_dim) {
  const Region a = ifp(sheet, m);
  return feasible_combine(a, relevant_nfps(a, obstacles, m), lower_dim);
}

// B ⊕ P for the fast path: the closure of NFP(B, −P) = B ⊕ P (P centrally symmetric).
Polygon grown_by(const Polygon& moving, const Polygon& p) {
  const Nfp n = nfp(moving, p);
  if (n.closure.size() != 1) throw Error(ErrorCode::internal, "feasible: B ⊕ P is not one polygon");
  return n.closure[0];
}

FeasibleResult run(const FeasibleProblem& problem, bool lower_dim) {
  if (problem.clearance < 0) throw Error(ErrorCode::invalid_argument, "clearance must be >= 0");
  if (problem.clearance > 0 && lower_dim)
    return clearance_feasible(
        problem, [&](const Polygon& g) { return feasible_core(problem.sheet, problem.obstacles, g, true); }, grown_by);
  FeasibleResult r;
  if (problem.clearance == 0) {
    r.feasible = feasible_core(problem.sheet, problem.obstacles, problem.moving, lower_dim);
  } else {  // the regularized peer: the octagon only (its empty set proves nothing either way)
    r.feasible = feasible_core(problem.sheet, problem.obstacles, grown_by(problem.moving, clearance_octagon(problem.clearance)),
                               lower_dim);
    r.exact = false;
    verify_clearance_vertices(problem, r.feasible);
  }
  assign_bottom_left(r);
  return r;
}

}  // namespace

const FeasibleStats& last_feasible_stats() { return g_stats; }

FeasibleResult feasible_set_regularized(const FeasibleProblem& problem) { return run(problem, false); }

// ---- σ > 0 ---------------------------------------------------------------------------------------
Rational octagon_c(const Rational& sigma) {
  Rational ratio(1414214, 1000000);
  ratio.canonicalize();  // mpq_class(n, d) is not reduced; GMP needs canonical operands
  const Rational c = sigma * ratio;
  if (c * c < 2 * sigma * sigma) throw Error(ErrorCode::internal, "octagon: c² < 2σ²");  // never: see header
  return c;
}

Polygon clearance_octagon(const Rational& s) {
  const Rational k = octagon_c(s) - s;  // vertices (±σ, ±k), (±k, ±σ) on |x| + |y| = c
  return make_polygon({{s, -k}, {s, k}, {k, s}, {-k, s}, {-s, k}, {-s, -k}, {-k, -s}, {k, -s}}, {});
}

namespace {

// exact angular order of nonzero vectors, starting at the +x axis
int half_plane(const Point2& p) { return (p.y > 0 || (p.y == 0 && p.x > 0)) ? 0 : 1; }
bool angle_less(const Point2& a, const Point2& b) {
  const int ha = half_plane(a), hb = half_plane(b);
  if (ha != hb) return ha < hb;
  return a.x * b.y - a.y * b.x > 0;
}

// q = r² for a rational r ≥ 0?
bool rational_sqrt(const Rational& q, Rational& r) {
  if (q < 0 || !mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t())) return false;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  r = Rational(n, d);
  r.canonicalize();
  return true;
}

// the point of the unit circle at parameter t: ((1 − t²), 2t) / (1 + t²)
Point2 circle_point(const Rational& t) {
  const Rational w = 1 + t * t;
  return {(1 - t * t) / w, 2 * t / w};
}

}  // namespace

std::vector<Point2> clearance_directions(const FeasibleProblem& problem, int level) {
  // t-grid step 1/M and a convergent P_{n−1}/P_n of tan 22.5° = √2 − 1 (Pell numbers), per level
  static const long kM[] = {0, 4, 8, 16};
  static const long kConv[][2] = {{0, 1}, {169, 408}, {2378, 5741}, {13860, 33461}};
  if (level < 1 || level > 3) throw Error(ErrorCode::internal, "clearance_directions: level out of range");
  std::vector<Point2> first;  // first-quadrant unit vectors
  for (long j = 0; 2 * j <= kM[level]; ++j) {
    Rational t(j, kM[level]);
    t.canonicalize();
    first.push_back(circle_point(t));
  }
  Rational tc(kConv[level][0], kConv[level][1]);
  tc.canonicalize();
  first.push_back(circle_point(tc));
  std::vector<Point2> dirs;
  for (const Point2& u : first)
    for (const Point2& v : {u, Point2{u.y, u.x}})
      for (int sx : {1, -1})
        for (int sy : {1, -1}) dirs.push_back({sx * v.x, sy * v.y});
  // ±(unit normal) of every input edge whose length is rational: exact in that contact direction
  auto edges = [&](const Polygon& p) {
    for_each_ring_edge(p, [&](const Point2& a, const Point2& b) {
      const Rational dx = b.x - a.x, dy = b.y - a.y;
      Rational len;
      if (!rational_sqrt(dx * dx + dy * dy, len)) return;
      dirs.push_back({dy / len, -dx / len});
      dirs.push_back({-dy / len, dx / len});
    });
  };
  edges(problem.sheet);
  limits::checkpoint();  // issue #13: per-input budget
  for (const Polygon& o : problem.obstacles) edges(o);
  edges(problem.moving);
  std::sort(dirs.begin(), dirs.end(), angle_less);
  dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
  return dirs;
}

Polygon circumscribed_polygon(const std::vector<Point2>& u, const Rational& sigma) {
  // consecutive tangents u_k·x = σ, u_{k+1}·x = σ meet at σ(u_k + u_{k+1}) / (1 + u_k·u_{k+1})
  Ring r;
  for (size_t k = 0; k < u.size(); ++k) {
    const Point2 &a = u[k], &b = u[(k + 1) % u.size()];
    const Rational f = sigma / (1 + a.x * b.x + a.y * b.y);
    r.push_back({f * (a.x + b.x), f * (a.y + b.y)});
  }
  return make_polygon(std::move(r), {});
}

Polygon inscribed_polygon(const std::vector<Point2>& u, const Rational& sigma) {
  Ring r;
  for (const Point2& d : u) r.push_back({sigma * d.x, sigma * d.y});
  return make_polygon(std::move(r), {});
}

FeasibleResult clearance_feasible(const FeasibleProblem& problem, const std::function<Region(const Polygon&)>& core,
                                  const std::function<Polygon(const Polygon&, const Polygon&)>& grow) {
  const Rational& sigma = problem.clearance;
  FeasibleResult r;
  r.exact = false;
  r.feasible = core(grow(problem.moving, clearance_octagon(sigma)));
  size_t tested = 0;
  for (int level = 1; r.feasible.empty() && level <= 3; ++level) {
    const std::vector<Point2> dirs = clearance_directions(problem, level);
    const Region in = core(grow(problem.moving, inscribed_polygon(dirs, sigma)));
    if (in.empty()) {  // F_σ ⊆ F_in = ∅: proven
      r.exact = true;
      break;
    }
    r.feasible = core(grow(problem.moving, circumscribed_polygon(dirs, sigma)));
    if (!r.feasible.empty()) break;
    std::vector<Point2> cand;
    for (const Polygon& f : in.faces) {
      cand.insert(cand.end(), f.outer.begin(), f.outer.end());
      for (const Ring& h : f.holes) cand.insert(cand.end(), h.begin(), h.end());
    }
    for (const Segment2& e : in.edges) cand.insert(cand.end(), {e.a, e.b});
    cand.insert(cand.end(), in.points.begin(), in.points.end());
    std::sort(cand.begin(), cand.end(), [](const Point2& a, const Point2& b) { return bottom_left_less(a, b); });
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    for (const Point2& v : cand) {
      ++tested;
      if (satisfies_clearance(problem, v)) {  // the lowest verified vertex: an exact witness
        r.feasible.points = {v};
        break;
      }
    }
  }
  if (r.feasible.empty() && !r.exact) {
    r.decided = false;
    r.undecided_reason = "clearance " + to_string(sigma) +
                         ": every circumscribed-polygon (conservative) feasible set is empty, the inscribed-polygon "
                         "superset is not, and none of its " +
                         std::to_string(tested) + " vertices has clearance >= sigma; emptiness is not proven";
  }
  verify_clearance_vertices(problem, r.feasible);
  assign_bottom_left(r);
  return r;
}

namespace {
Rational box_dist2(const Box2& a, const Box2& b) {
  Rational dx = 0, dy = 0;
  if (a.max.x < b.min.x) dx = b.min.x - a.max.x;
  if (b.max.x < a.min.x) dx = a.min.x - b.max.x;
  if (a.max.y < b.min.y) dy = b.min.y - a.max.y;
  if (b.max.y < a.min.y) dy = a.min.y - b.max.y;
  return dx * dx + dy * dy;
}
}  // namespace

bool satisfies_clearance(const FeasibleProblem& problem, const Point2& v) {
  const Polygon bv = translated(problem.moving, v);
  if (!contains(problem.sheet, bv)) return false;
  const Rational s2 = problem.clearance * problem.clearance;
  const Box2 bb = bounding_box(bv);
  bool ok = true;
  // B+v ⊆ S, so dist(B+v, ∂S) is attained between two boundary edges
  for_each_ring_edge(problem.sheet, [&](const Point2& p, const Point2& q) {
    if (!ok) return;
    Box2 eb{{std::min(p.x, q.x), std::min(p.y, q.y)}, {std::max(p.x, q.x), std::max(p.y, q.y)}};
    if (box_dist2(eb, bb) >= s2) return;
    for_each_ring_edge(bv, [&](const Point2& c, const Point2& d) {
      if (ok && squared_distance(p, q, c, d) < s2) ok = false;
    });
  });
  if (!ok) return false;
  for (const Polygon& o : problem.obstacles) {
    if (box_dist2(bounding_box(o), bb) >= s2) continue;
    if (clearance2(o, bv) < s2) return false;
  }
  return true;
}

void verify_clearance_vertices(const FeasibleProblem& problem, const Region& region) {
  auto check = [&](const Point2& v) {
    if (!satisfies_clearance(problem, v))
      throw Error(ErrorCode::internal, "feasible: output vertex (" + to_string(v.x) + ", " + to_string(v.y) +
                                           ") violates the clearance " + to_string(problem.clearance));
  };
  for (const Polygon& f : region.faces) {
    for (const Point2& v : f.outer) check(v);
    for (const Ring& h : f.holes)
      for (const Point2& v : h) check(v);
  }
  for (const Segment2& e : region.edges) {
    check(e.a);
    check(e.b);
  }
  for (const Point2& p : region.points) check(p);
}

// ---- canonical form ------------------------------------------------------------------------------
// merge_collinear: the one copy in packoracle/region.hpp (issue #14).

namespace {
// Drops straight-through vertices (prev, v, next collinear): the point set is unchanged, and the
// Boolean and the arrangement paths then print the same rings. A vertex where another ring of the
// face touches stays (dropping it would leave that ring touching an edge's interior).
void drop_straight_vertices(Ring& r, const std::vector<Point2>& shared) {
  Ring out;
  for (size_t i = 0; i < r.size(); ++i) {
    const Point2& a = r[(i + r.size() - 1) % r.size()];
    const Point2& c = r[(i + 1) % r.size()];
    if (orientation(a, r[i], c) != 0 || std::binary_search(shared.begin(), shared.end(), r[i], lex_less)) out.push_back(r[i]);
  }
  if (out.size() >= 3) r = std::move(out);
}
// The vertices that two rings of p share (each ring is simple, so a repeat is a touching point).
std::vector<Point2> shared_vertices(const Polygon& p) {
  if (p.holes.empty()) return {};
  std::vector<Point2> all(p.outer);
  for (const Ring& h : p.holes) all.insert(all.end(), h.begin(), h.end());
  std::sort(all.begin(), all.end(), lex_less);
  std::vector<Point2> shared;
  for (size_t i = 0; i + 1 < all.size(); ++i)
    if (all[i] == all[i + 1] && (shared.empty() || shared.back() != all[i])) shared.push_back(all[i]);
  return shared;
}
}  // namespace

void finish_region(Region& r) {
  for (Polygon& f : r.faces) {
    const std::vector<Point2> shared = shared_vertices(f);
    drop_straight_vertices(f.outer, shared);
    for (Ring& h : f.holes) drop_straight_vertices(h, shared);
  }
  r.edges = merge_collinear(r.edges);
  std::vector<Point2> pts;
  for (const Point2& p : r.points) {
    bool covered = false;
    for (const Polygon& f : r.faces)
      if (locate(p, f) != Location::outside) {
        covered = true;
        break;
      }
    for (size_t i = 0; !covered && i < r.edges.size(); ++i)
      if (on_segment(p, r.edges[i].a, r.edges[i].b)) covered = true;
    if (!covered) pts.push_back(p);
  }
  r.points = std::move(pts);
  canonicalize(r);
}

}  // namespace detail

FeasibleResult feasible_set(const FeasibleProblem& problem) { return detail::run(problem, true); }

}  // namespace packoracle
