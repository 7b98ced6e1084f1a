// Properties of the closed feasible set (§1.4–1.5, issues #2 and #14) against oracles that share no
// code with feasible_set or feasible_set_reference:
//  - membership: t ∈ F ⟺ contains(S, B+t) ∧ no interiors_overlap(O_i, B+t) (predicates.hpp only, no
//    NFP / IFP / arrangement), at random points of a fine rational grid, at F's vertices, edge
//    midpoints, edge ends and just beyond them, and at the candidate points below;
//  - bottom-left == the lexicographic minimum of the directly feasible candidates: endpoints and
//    pairwise intersection points of all contact segments (vertex of S or O_i minus an edge of B,
//    edge minus a vertex), computed here; every vertex, edge end and isolated point of F is one;
//  - fast == reference (two exact constructions);
//  - σ > 0: every probed point of F has clearance ≥ σ (satisfies_clearance: exact distances), and a
//    decided empty answer has no probed point with clearance ≥ σ.
// Instances: integer grids, exact slots / pockets / wall gaps of exactly the part's size (F
// lower-dimensional), exactly scaled by 1/3, 1/10, 3/1024 and shifted by large rationals, obstacles
// nudged by 2^-40 or 1/997 (near-touching), and every coordinate replaced by the binary64 it reads as.
// Seed: RC_PARAMS set by CTest (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>

#include "packoracle/error.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "tests/nest2d/test_feasible_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

Rational frac(long n, long d) {
  Rational q(n, d);
  q.canonicalize();  // mpq_class(n, d) is not reduced
  return q;
}

// ---- generators ------------------------------------------------------------------------------------
// Rectangle, or an L (a rectangle with one corner block removed), on the integer grid.
Polygon gen_ortho_piece(int x0, int y0, int w, int h) {
  const int shape = (w >= 2 && h >= 2) ? *rc::gen::inRange(0, 3) : 0;
  if (shape == 0) return rect(x0, y0, x0 + w, y0 + h);
  const int cw = *rc::gen::inRange(1, w), ch = *rc::gen::inRange(1, h);
  const int x1 = x0 + w, y1 = y0 + h;
  if (shape == 1)
    return make_polygon({P(x0, y0), P(x1, y0), P(x1, y1 - ch), P(x1 - cw, y1 - ch), P(x1 - cw, y1), P(x0, y1)}, {});
  return make_polygon({P(x0, y0), P(x1 - cw, y0), P(x1 - cw, y0 + ch), P(x1, y0 + ch), P(x1, y1), P(x0, y1)}, {});
}

// Convex polygon with slanted edges: the hull of 3–5 points of a small grid; a unit triangle if degenerate.
Polygon gen_convex_piece(int x0, int y0, int size) {
  std::vector<Point2> pts;
  const int n = *rc::gen::inRange(3, 6);
  for (int i = 0; i < n; ++i) pts.push_back(P(x0 + *rc::gen::inRange(0, size + 1), y0 + *rc::gen::inRange(0, size + 1)));
  const Ring h = convex_hull(pts);
  if (h.size() >= 3) return make_polygon(h, {});
  return make_polygon({P(x0, y0), P(x0 + 1, y0), P(x0, y0 + 1)}, {});
}

// Random obstacles on an integer grid; a sheet hole sometimes.
FeasibleProblem gen_grid_instance(int max_obstacles, bool slanted) {
  FeasibleProblem pr;
  const int w = *rc::gen::inRange(3, 7), h = *rc::gen::inRange(3, 6);
  std::vector<Ring> holes;
  if (w >= 5 && h >= 4 && *rc::gen::inRange(0, 4) == 0) {
    const int hx = *rc::gen::inRange(1, w - 2), hy = *rc::gen::inRange(1, h - 2);
    holes.push_back(rect_ring(hx, hy, hx + 1, hy + 1));
  }
  pr.sheet = slanted && *rc::gen::inRange(0, 3) == 0 ? gen_convex_piece(0, 0, 6) : make_polygon(rect_ring(0, 0, w, h), holes);
  const int n = *rc::gen::inRange(0, max_obstacles + 1);
  for (int i = 0; i < n; ++i) {
    if (slanted && *rc::gen::inRange(0, 2) == 0)
      pr.obstacles.push_back(gen_convex_piece(*rc::gen::inRange(-1, w), *rc::gen::inRange(-1, h), 3));
    else
      pr.obstacles.push_back(gen_ortho_piece(*rc::gen::inRange(0, w), *rc::gen::inRange(0, h), *rc::gen::inRange(1, 4),
                                             *rc::gen::inRange(1, 4)));
  }
  pr.moving = slanted ? gen_convex_piece(0, 0, *rc::gen::inRange(1, 3))
                      : gen_ortho_piece(*rc::gen::inRange(-1, 2), *rc::gen::inRange(-1, 2), *rc::gen::inRange(1, 4),
                                        *rc::gen::inRange(1, 3));
  return pr;
}

// Exact fits built from the part's own bounding box (w × h): a vertical slot of width w, a
// horizontal slot of height h, a pocket of exactly w × h, or an obstacle exactly w from the wall.
FeasibleProblem gen_exact_fit_instance() {
  FeasibleProblem pr;
  pr.moving = *rc::gen::inRange(0, 2) == 0 ? gen_ortho_piece(0, 0, *rc::gen::inRange(1, 4), *rc::gen::inRange(1, 3))
                                           : gen_convex_piece(0, 0, *rc::gen::inRange(1, 3));
  const Box2 mb = bounding_box(pr.moving);
  const long w = Rational(mb.max.x - mb.min.x).get_num().get_si(), h = Rational(mb.max.y - mb.min.y).get_num().get_si();
  const long a = *rc::gen::inRange(0, 3), extra = *rc::gen::inRange(1, 3), k = *rc::gen::inRange(1, 4);
  const long W = a + w + extra, H = h + k + *rc::gen::inRange(0, 2);
  pr.sheet = rect(0, 0, W, H);
  switch (*rc::gen::inRange(0, 4)) {
    case 0:  // vertical slot x ∈ [a, a+w] of height k
      if (a > 0) pr.obstacles.push_back(rect(0, 0, a, k));
      pr.obstacles.push_back(rect(a + w, 0, W, k));
      break;
    case 1:  // horizontal slot y ∈ [k, k+h] along the left wall, open to the right
      pr.sheet = rect(0, 0, W, k + h + 1);
      pr.obstacles.push_back(rect(0, 0, a + w, k));
      pr.obstacles.push_back(rect(0, k + h, a + w, k + h + 1));
      break;
    case 2:  // pocket [a, a+w] × [0, h]
      if (a > 0) pr.obstacles.push_back(rect(0, 0, a, H));
      pr.obstacles.push_back(rect(a + w, 0, W, H));
      pr.obstacles.push_back(rect(a, h, a + w, H));
      break;
    default:  // obstacle exactly w from the left wall, plus a random one
      pr.obstacles.push_back(rect(w, 0, w + 1, k));
      pr.obstacles.push_back(gen_ortho_piece(*rc::gen::inRange(0, int(W)), *rc::gen::inRange(0, int(H)), 1, 1));
  }
  return pr;
}

// An exact affine map x → s·x + o of the scene (the part gets its own shift): exact fits stay exact.
struct Frame {
  Rational s = 1;
  Point2 scene{0, 0}, part{0, 0};
};
Polygon mapped(const Polygon& p, const Rational& s, const Point2& o) {
  auto f = [&](Ring r) {
    for (Point2& v : r) v = {s * v.x + o.x, s * v.y + o.y};
    return r;
  };
  std::vector<Ring> holes;
  for (const Ring& h : p.holes) holes.push_back(f(h));
  return make_polygon(f(p.outer), holes);
}
Rational binary64(const Rational& v) { return Rational(v.get_d()); }  // the double nearest v, exactly
Polygon binary64_read(const Polygon& p) {
  auto f = [&](Ring r) {
    for (Point2& v : r) v = {binary64(v.x), binary64(v.y)};
    return r;
  };
  std::vector<Ring> holes;
  for (const Ring& h : p.holes) holes.push_back(f(h));
  return make_polygon(f(p.outer), holes);
}

// Applies a random frame, and sometimes a near-touching nudge or a binary64 reading. The grid probe
// points of an instance are frame.scene − frame.part + s·(k/8, l/8).
FeasibleProblem hardened(FeasibleProblem pr, Frame& fr) {
  fr.s = *rc::gen::element(frac(1, 1), frac(1, 3), frac(1, 10), frac(3, 1024));
  switch (*rc::gen::inRange(0, 4)) {
    case 0: break;
    case 1: fr.scene = {Rational(1000000000) + frac(1, 3), Rational(-1000000) - frac(1, 7)}; break;
    case 2: fr.scene = {Rational(0.1), Rational(1e6 + 0.1)}; break;  // doubles, exactly
    default: fr.scene = {frac(5, 7), frac(-2, 3)};
  }
  if (*rc::gen::inRange(0, 2) == 0) fr.part = {frac(-1, 9), Rational(1e-3)};
  FeasibleProblem out;
  out.clearance = pr.clearance;
  out.sheet = mapped(pr.sheet, fr.s, fr.scene);
  for (const Polygon& o : pr.obstacles) out.obstacles.push_back(mapped(o, fr.s, fr.scene));
  out.moving = mapped(pr.moving, fr.s, fr.part);
  const int mode = *rc::gen::inRange(0, 4);
  if (mode == 1 && !out.obstacles.empty()) {  // near-touching: one obstacle moved by a tiny rational
    const size_t i = *rc::gen::inRange<size_t>(0, out.obstacles.size());
    const Rational d = fr.s * *rc::gen::element(frac(1, 997), Rational(std::ldexp(1.0, -40)));
    const int dir = *rc::gen::inRange(0, 4);
    const Point2 v = dir == 0 ? Point2{d, 0} : dir == 1 ? Point2{-d, 0} : dir == 2 ? Point2{0, d} : Point2{0, -d};
    out.obstacles[i] = translated(out.obstacles[i], v);
  } else if (mode == 2) {  // every coordinate read as binary64
    out.sheet = binary64_read(out.sheet);
    for (Polygon& o : out.obstacles) o = binary64_read(o);
    out.moving = binary64_read(out.moving);
  }
  RC_TAG(mode == 1 ? "nudged" : mode == 2 ? "binary64" : "exact");
  return out;
}

FeasibleProblem gen_hard_instance(int max_obstacles, Frame& fr) {
  const int kind = *rc::gen::inRange(0, 3);
  FeasibleProblem pr = kind == 0 ? gen_exact_fit_instance() : gen_grid_instance(max_obstacles, kind == 2);
  return hardened(std::move(pr), fr);
}

std::string describe(const FeasibleProblem& pr) {
  std::string s = "sheet " + str(Region{{pr.sheet}, {}, {}}) + "\nmoving " + str(Region{{pr.moving}, {}, {}});
  for (const Polygon& o : pr.obstacles) s += "\nobstacle " + str(Region{{o}, {}, {}});
  if (pr.clearance != 0) s += "\nclearance " + to_string(pr.clearance);
  return s;
}

// ---- the independent candidate points ---------------------------------------------------------------
template <class F>
void ring_edges(const Polygon& p, F f) {
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
}
template <class F>
void vertices(const Polygon& p, F f) {
  for (const Point2& v : p.outer) f(v);
  for (const Ring& h : p.holes)
    for (const Point2& v : h) f(v);
}

// {t : bbox(B)+t ⊆ bbox(S)} ⊇ F
Box2 translation_box(const FeasibleProblem& pr) {
  const Box2 sb = bounding_box(pr.sheet), mb = bounding_box(pr.moving);
  return {{sb.min.x - mb.min.x, sb.min.y - mb.min.y}, {sb.max.x - mb.max.x, sb.max.y - mb.max.y}};
}
bool in_box(const Box2& b, const Point2& p) {
  return b.min.x <= p.x && p.x <= b.max.x && b.min.y <= p.y && p.y <= b.max.y;
}

// The translations where B+t touches A with a vertex on an edge: {a − e_B} and {e_A − b}.
std::vector<Segment2> contact_segments(const FeasibleProblem& pr, const Box2& box) {
  std::vector<Segment2> out;
  auto keep = [&](const Point2& p, const Point2& q) {
    if (std::max(p.x, q.x) < box.min.x || std::min(p.x, q.x) > box.max.x || std::max(p.y, q.y) < box.min.y ||
        std::min(p.y, q.y) > box.max.y)
      return;
    out.push_back({p, q});
  };
  std::vector<const Polygon*> fixed{&pr.sheet};
  for (const Polygon& o : pr.obstacles) fixed.push_back(&o);
  for (const Polygon* a : fixed) {
    vertices(*a, [&](const Point2& va) {
      ring_edges(pr.moving, [&](const Point2& b0, const Point2& b1) {
        keep({va.x - b0.x, va.y - b0.y}, {va.x - b1.x, va.y - b1.y});
      });
    });
    ring_edges(*a, [&](const Point2& a0, const Point2& a1) {
      vertices(pr.moving, [&](const Point2& vb) { keep({a0.x - vb.x, a0.y - vb.y}, {a1.x - vb.x, a1.y - vb.y}); });
    });
  }
  return out;
}

// Endpoints and pairwise intersection points (non-parallel pairs; a collinear overlap's ends are
// endpoints) of the contact segments, inside the translation box.
std::vector<Point2> candidate_points(const FeasibleProblem& pr) {
  const Box2 box = translation_box(pr);
  if (box.max.x < box.min.x || box.max.y < box.min.y) return {};
  const std::vector<Segment2> segs = contact_segments(pr, box);
  std::vector<Point2> out;
  for (const Segment2& s : segs) out.insert(out.end(), {s.a, s.b});
  struct D {
    double x0, y0, x1, y1;
  };
  std::vector<D> db;
  for (const Segment2& s : segs) {  // widened double boxes: only to skip pairs that cannot meet
    const double ax = s.a.x.get_d(), ay = s.a.y.get_d(), bx = s.b.x.get_d(), by = s.b.y.get_d();
    const double e = 1e-9 * (1 + std::max({std::fabs(ax), std::fabs(ay), std::fabs(bx), std::fabs(by)}));
    db.push_back({std::min(ax, bx) - e, std::min(ay, by) - e, std::max(ax, bx) + e, std::max(ay, by) + e});
  }
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size(); ++j) {
      if (db[i].x1 < db[j].x0 || db[j].x1 < db[i].x0 || db[i].y1 < db[j].y0 || db[j].y1 < db[i].y0) continue;
      const Point2 &a = segs[i].a, &b = segs[i].b, &c = segs[j].a, &d = segs[j].b;
      const Rational ux = b.x - a.x, uy = b.y - a.y, vx = d.x - c.x, vy = d.y - c.y;
      const Rational den = ux * vy - uy * vx;
      if (den == 0) continue;
      const Rational t = ((c.x - a.x) * vy - (c.y - a.y) * vx) / den;
      const Rational u = ((c.x - a.x) * uy - (c.y - a.y) * ux) / den;
      if (t < 0 || t > 1 || u < 0 || u > 1) continue;
      out.push_back({a.x + t * ux, a.y + t * uy});
    }
  std::vector<Point2> in;
  for (const Point2& p : out)
    if (in_box(box, p)) in.push_back(p);
  std::sort(in.begin(), in.end(), [](const Point2& p, const Point2& q) { return bottom_left_less(p, q); });
  in.erase(std::unique(in.begin(), in.end()), in.end());
  return in;
}

// ---- probes ------------------------------------------------------------------------------------------
std::vector<Point2> probe_points(const Frame& fr, const Region& f, int random_count) {
  std::vector<Point2> pts;
  const Point2 o{fr.scene.x - fr.part.x, fr.scene.y - fr.part.y};
  for (int i = 0; i < random_count; ++i) {  // the 1/8 grid of [-1, 9]² (scene units), sometimes nudged
    Rational x = o.x + fr.s * frac(*rc::gen::inRange(-8, 72), 8), y = o.y + fr.s * frac(*rc::gen::inRange(-8, 72), 8);
    if (*rc::gen::inRange(0, 4) == 0) x += fr.s * frac(*rc::gen::element(-1, 1), 1 << 20);
    pts.push_back({x, y});
  }
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2 &p = r[i], &q = r[(i + 1) % r.size()];
      pts.push_back(p);
      pts.push_back({(p.x + q.x) / 2, (p.y + q.y) / 2});
    }
  };
  for (const Polygon& face : f.faces) {
    ring(face.outer);
    for (const Ring& h : face.holes) ring(h);
  }
  for (const Segment2& e : f.edges) {
    pts.insert(pts.end(), {e.a, e.b, Point2{(e.a.x + e.b.x) / 2, (e.a.y + e.b.y) / 2}});
    pts.push_back({e.a.x + (e.a.x - e.b.x) / 64, e.a.y + (e.a.y - e.b.y) / 64});  // just beyond the ends
    pts.push_back({e.b.x + (e.b.x - e.a.x) / 64, e.b.y + (e.b.y - e.a.y) / 64});
    pts.push_back({(e.a.x + e.b.x) / 2 + fr.s / 4096, (e.a.y + e.b.y) / 2 + fr.s / 4096});  // just off the edge
  }
  for (const Point2& p : f.points) {
    pts.push_back(p);
    pts.push_back({p.x + fr.s / 64, p.y});
    pts.push_back({p.x, p.y - fr.s / 64});
  }
  return pts;
}

// t ∈ F ⟺ the direct test, at every probe point and (optionally) at every candidate point.
void check_membership(const FeasibleProblem& pr, const Region& f, const std::vector<Point2>& pts) {
  for (const Point2& p : pts) {
    const bool in_f = contains_point(f, p), direct = direct_member(pr, p);
    if (in_f != direct)
      RC_FAIL(describe(pr) + "\nF: " + str(f) + "\np " + str(p) + (direct ? " feasible but not in F" : " in F but infeasible"));
  }
}

// The lexicographic minimum of the directly feasible candidate points.
std::optional<Point2> brute_bottom_left(const FeasibleProblem& pr, const std::vector<Point2>& cand) {
  for (const Point2& p : cand)  // sorted by (y, x)
    if (direct_member(pr, p)) return p;
  return std::nullopt;
}

}  // namespace

TEST_CASE("feasible properties: independent oracles", "[property][feasible]") {
  rc::prop("t in F <=> contains(S, B+t) and no interiors_overlap, hard instances, sigma = 0", [] {
    Frame fr;
    const FeasibleProblem pr = gen_hard_instance(3, fr);
    const FeasibleResult f = feasible_set(pr);
    RC_ASSERT(f.exact);
    RC_ASSERT(f.decided);
    check_membership(pr, f.feasible, probe_points(fr, f.feasible, 16));
    RC_TAG(f.dimension);
  });

  rc::prop("bottom_left == min of the directly feasible contact-segment candidates (small cases)", [] {
    Frame fr;
    const FeasibleProblem pr = gen_hard_instance(2, fr);
    const FeasibleResult f = feasible_set(pr);
    const std::vector<Point2> cand = candidate_points(pr);
    const std::optional<Point2> brute = brute_bottom_left(pr, cand);
    if (f.bottom_left.has_value() != brute.has_value() || (brute && *f.bottom_left != *brute))
      RC_FAIL(describe(pr) + "\nF: " + str(f.feasible) + "\nbottom_left " + (f.bottom_left ? str(*f.bottom_left) : "none") +
              "\nbrute " + (brute ? str(*brute) : "none"));
    RC_ASSERT((f.dimension == -1) == !brute);
    // every candidate point below the minimum is outside F, and F agrees with the direct test on
    // the candidates (they include every vertex of the true F)
    check_membership(pr, f.feasible, cand);
    RC_TAG(f.dimension);
  });

  rc::prop("fast feasible_set == feasible_set_reference, hard instances, sigma = 0", [] {
    Frame fr;
    const FeasibleProblem pr = gen_hard_instance(3, fr);
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    if (!same_region(fast.feasible, ref.feasible))
      RC_FAIL(describe(pr) + "\nfast " + str(fast.feasible) + "\nref  " + str(ref.feasible));
    RC_ASSERT(fast.dimension == ref.dimension);
    RC_ASSERT(fast.bottom_left == ref.bottom_left);
    RC_TAG(fast.dimension);
  });

  rc::prop("sigma > 0: fast == reference (both with the same polygon ladder, independent cores)", [] {
    FeasibleProblem pr = gen_grid_instance(2, false);
    pr.clearance = *rc::gen::element(frac(1, 4), frac(1, 2));
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    if (!same_region(fast.feasible, ref.feasible))
      RC_FAIL(describe(pr) + "\nfast " + str(fast.feasible) + "\nref  " + str(ref.feasible));
    RC_ASSERT(fast.exact == ref.exact);
    RC_ASSERT(fast.decided == ref.decided);
    RC_ASSERT(fast.bottom_left == ref.bottom_left);
  });

  // Diamond sheet |x|+|y| ≤ σ(1 + d) + c0 around a diamond part |x|+|y| ≤ σ: by hand (docs/feasible.md
  // §4.1) a placement exists iff d² ≥ 2, and then F_σ = {|px|+|py| ≤ σ(d − √2)}. d is the binary64
  // √2 moved by up to ±2^12 ulps, or d = 1.4142136 ± small rationals: the octagon never decides.
  rc::prop("sigma > 0 on diamond sheets: never a false 'empty', never a false placement (hand oracle)", [] {
    const Rational sigma = *rc::gen::element(frac(1, 1), frac(1, 3), frac(7, 5));
    Rational d;
    if (*rc::gen::inRange(0, 2) == 0) {
      d = Rational(std::nextafter(std::sqrt(2.0), 0.0));
      for (int k = *rc::gen::element(-1, 1) * *rc::gen::inRange(0, 4097); k != 0; k += (k > 0 ? -1 : 1))
        d = Rational(std::nextafter(d.get_d(), k > 0 ? 2.0 : 0.0));
    } else {
      d = Q("1.4142136") + frac(*rc::gen::element(-1, 1) * *rc::gen::inRange(0, 201), 1000000000);
    }
    const Rational a = sigma * (1 + d);
    FeasibleProblem pr;
    pr.sheet = make_polygon({{a, 0}, {0, a}, {-a, 0}, {0, -a}}, {});
    pr.moving = make_polygon({{sigma, 0}, {0, sigma}, {-sigma, 0}, {0, -sigma}}, {});
    pr.clearance = sigma;
    const FeasibleResult f = feasible_set(pr);
    const bool exists = d * d >= 2;
    auto in_hand = [&](const Point2& p) {  // e = σd − |px| − |py| ≥ σ√2
      const Rational e = sigma * d - abs(p.x) - abs(p.y);
      return e >= 0 && e * e >= 2 * sigma * sigma;
    };
    RC_ASSERT(!(exists && f.decided && f.feasible.empty()));  // never "cannot be placed" wrongly
    if (!exists) RC_ASSERT(f.feasible.empty());
    for (const Polygon& face : f.feasible.faces)
      for (const Point2& v : face.outer) RC_ASSERT(in_hand(v));
    for (const Point2& v : f.feasible.points) RC_ASSERT(in_hand(v));
    RC_CLASSIFY(!f.decided, "undecided");
    RC_CLASSIFY(f.decided && f.feasible.empty(), "proven empty");
    RC_CLASSIFY(!f.feasible.empty(), "placed");
  });

  rc::prop("sigma > 0: F is sound (exact clearance at every probed point), a decided empty F has no probed placement",
           [] {
             Frame fr;
             FeasibleProblem pr = gen_grid_instance(2, false);
             pr.clearance = *rc::gen::element(frac(1, 4), frac(1, 2), frac(1, 3));
             pr = hardened(std::move(pr), fr);
             const FeasibleResult f = feasible_set(pr);
             RC_ASSERT(f.exact == (f.decided && f.feasible.empty()));  // σ > 0: exact only for a proven ∅
             std::vector<Point2> pts = probe_points(fr, f.feasible, 10);
             for (const Point2& p : pts) {
               if (contains_point(f.feasible, p) && !detail::satisfies_clearance(pr, p))
                 RC_FAIL(describe(pr) + "\nF: " + str(f.feasible) + "\np " + str(p) + " in F, clearance < sigma");
               if (f.decided && f.feasible.empty() && detail::satisfies_clearance(pr, p))
                 RC_FAIL(describe(pr) + "\nF proven empty but p " + str(p) + " has clearance >= sigma");
             }
             RC_CLASSIFY(f.feasible.empty(), f.decided ? "empty, proven" : "empty, undecided");
           });
}
