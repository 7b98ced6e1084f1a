// No-fit polygon with exact cracks (§1.2, issue #2 kernel 1; design in docs/nfp_ifp.md).
//   closure  = A ⊕ (−B)                     CGAL reduced convolution (nfp_cgal.cpp)
//   O        = int A ⊕ int(−B)              the open overlap locus
//   cracks   = int(closure) \ O             lower-dimensional; carried by reduced-convolution segments
// Crack recovery: split the reduced-convolution segments at their mutual intersections; each open
// piece has a constant status (∂O ⊆ reduced convolution, docs/nfp_ifp.md §2); a piece that is not on
// ∂closure lies in int(closure) and is a crack iff the direct test says B+m does not overlap A.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/core/filtered_kernel.hpp"
#include "src/geom2d/internal.hpp"
#include "src/geom2d/prepared.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {
namespace detail {

namespace {

// Every filtered sign and box below comes from the one filtered kernel (src/core/filtered_kernel.hpp,
// docs/filtered_kernel.md); when it cannot tell, GMP decides.
struct Vec {
  Rational x, y;
  fk::FPoint f;  // image of the exact vector
};
Vec make_vec(const Point2& a, const Point2& b) {
  Vec v{b.x - a.x, b.y - a.y, {}};
  v.f = fk::approx(Point2{v.x, v.y});
  return v;
}
Vec vec_of(Rational x, Rational y) {
  Vec v{std::move(x), std::move(y), {}};
  v.f = fk::approx(Point2{v.x, v.y});
  return v;
}
int cross_sign(const Vec& a, const Vec& b) {
  const int s = fk::cross(a.f, b.f);
  return s != fk::kUnknown ? s : sgn(a.x * b.y - a.y * b.x);
}
int dot_sign(const Vec& a, const Vec& b) {
  const int s = fk::dot(a.f, b.f);
  return s != fk::kUnknown ? s : sgn(a.x * b.x + a.y * b.y);
}

struct VertexCone {
  const Point2* v;
  Vec in, out;
  int turn;  // +1 convex, 0 straight, −1 reflex (interior on the left of every ring)
};
struct DirectedEdge {
  const Point2 *a, *b;
  Vec d;
};

void collect(const Polygon& p, std::vector<VertexCone>& verts, std::vector<DirectedEdge>& edges) {
  auto ring = [&](const Ring& r) {
    const size_t n = r.size();
    for (size_t i = 0; i < n; ++i) {
      const Point2& prev = r[(i + n - 1) % n];
      const Point2& cur = r[i];
      const Point2& next = r[(i + 1) % n];
      VertexCone c{&cur, make_vec(prev, cur), make_vec(cur, next), 0};
      c.turn = cross_sign(c.in, c.out);
      verts.push_back(std::move(c));
      edges.push_back({&cur, &next, make_vec(cur, next)});
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
}

// Is direction d in the closed angular range from c.in to c.out (counter-clockwise) of a convex or
// straight vertex? This is the convolution pairing condition (Guibas et al.; Behar & Lien's reduced
// convolution keeps exactly these pairs with convex vertices); closed, so parallel edges are kept.
bool in_cone(const Vec& d, const VertexCone& c) {
  if (c.turn < 0) return false;
  const int s1 = cross_sign(c.in, d), s2 = cross_sign(d, c.out);
  if (s1 < 0 || s2 < 0) return false;
  if (s1 == 0 && dot_sign(c.in, d) < 0) return false;
  if (s2 == 0 && dot_sign(d, c.out) < 0) return false;
  return true;
}

Point2 add(const Point2& a, const Point2& b) { return {a.x + b.x, a.y + b.y}; }

using DBox = fk::FBox;  // outward rounded: contains the exact box
inline DBox dbox(const Point2& a, const Point2& b) { return fk::box(a, b); }
inline bool dbox_meet(const DBox& p, const DBox& q) { return fk::meet(p, q); }

struct CSeg {
  Point2 a, b;
  DBox box;
  bool use_x;
  std::vector<Point2> cuts;
};

// p (known collinear with s) lies on the closed segment s
bool within(const Point2& p, const CSeg& s) {
  return std::min(s.a.x, s.b.x) <= p.x && p.x <= std::max(s.a.x, s.b.x) && std::min(s.a.y, s.b.y) <= p.y &&
         p.y <= std::max(s.a.y, s.b.y);
}


// A closed edge of the closure, with a filter box, for "is this point on ∂closure".
struct BEdge {
  const Point2 *a, *b;
  DBox box;
};

// ---- Fast direct overlap test (the classification of pieces and points) ------------------------
// Filtered signs on cached images; when the filter cannot certify a sign, the exact GMP predicate
// decides.
struct DPt {
  const Point2* p;
  fk::FPoint f;                 // image of the exact point
  const Point2* off = nullptr;  // when set, the exact point is *p + *off (translated lazily)
};
// The exact point, built only when a filter fails (translating the moving part eagerly for every
// probe dominated the cost on large parts).
inline Rational exact_x(const DPt& d) { return d.off ? Rational(d.p->x + d.off->x) : d.p->x; }
inline Rational exact_y(const DPt& d) { return d.off ? Rational(d.p->y + d.off->y) : d.p->y; }
DPt dpt(const Point2& q) { return {&q, fk::approx(q)}; }
int orient_f(const DPt& a, const DPt& b, const DPt& c) {
  const int s = fk::orient(a.f, b.f, c.f);
  if (s != fk::kUnknown) return s;
  if (!a.off && !b.off && !c.off) return fk::orientation(*a.p, *b.p, *c.p, a.f, b.f, c.f);  // no second approx
  return orientation({exact_x(a), exact_y(a)}, {exact_x(b), exact_y(b)}, {exact_x(c), exact_y(c)});
}
// The exact point behind d (*d.p itself, or the translate built once into buf).
inline const Point2& exact_pt(const DPt& d, std::optional<Point2>& buf) {
  if (!d.off) return *d.p;
  if (!buf) buf = Point2{d.p->x + d.off->x, d.p->y + d.off->y};
  return *buf;
}
// = locate(q, ring r). An edge whose box lies wholly above, below or left of q's box neither holds q
// nor changes the winding number of the ray to the right (issue #12: most edges of a large ring are
// dismissed on doubles); q's exact translate is built at most once.
Location locate_ring_f(const DPt& q, const std::vector<DPt>& r, const std::vector<fk::FBox>* boxes) {
  const fk::FBox qb = fk::box(q.f);
  std::optional<Point2> qbuf;
  int winding = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const DPt& a = r[i];
    const DPt& b = r[(i + 1) % r.size()];
    const fk::FBox eb = boxes ? (*boxes)[i] : fk::box(a.f, b.f);
    if (eb.y0 > qb.y1 || eb.y1 < qb.y0 || eb.x1 < qb.x0) continue;
    std::optional<Point2> abuf, bbuf;
    int ay = fk::cmp_y(a.f, q.f), by = fk::cmp_y(b.f, q.f);
    if (ay == fk::kUnknown) ay = cmp(exact_pt(a, abuf).y, exact_pt(q, qbuf).y);
    if (by == fk::kUnknown) by = cmp(exact_pt(b, bbuf).y, exact_pt(q, qbuf).y);
    if (ay > 0 && by > 0) continue;
    if (ay < 0 && by < 0) continue;
    int o = 0;  // a horizontal edge at q's height (ay = by = 0) is collinear with q
    if (ay != 0 || by != 0) {
      o = fk::orient(a.f, b.f, q.f);
      if (o == fk::kUnknown) o = orientation(exact_pt(a, abuf), exact_pt(b, bbuf), exact_pt(q, qbuf));
    }
    if (o == 0 && ay * by <= 0 && !(eb.x1 < qb.x0 || qb.x1 < eb.x0)) {
      const Rational &ax = exact_pt(a, abuf).x, &bx = exact_pt(b, bbuf).x, &qx = exact_pt(q, qbuf).x;
      if (std::min(ax, bx) <= qx && qx <= std::max(ax, bx)) return Location::boundary;
    }
    if (ay <= 0) {
      if (by > 0 && o > 0) ++winding;
    } else if (by <= 0 && o < 0) {
      --winding;
    }
  }
  return winding != 0 ? Location::inside : Location::outside;
}
struct DPoly {
  std::vector<std::vector<DPt>> rings;  // outer first
  DBox box;
  std::vector<std::vector<fk::FBox>> eboxes;  // edge boxes per ring (empty: computed on the fly)
};
// outward-rounded box of the exact points (issue #14: a probe box must contain its exact point)
inline DBox dpt_box(const DPt& a, const DPt& b) { return fk::box(a.f, b.f); }
Location locate_f(const DPt& q, const DPoly& poly) {
  const DBox qb = dpt_box(q, q);
  if (!dbox_meet(qb, poly.box)) return Location::outside;
  auto boxes = [&](size_t h) { return poly.eboxes.empty() ? nullptr : &poly.eboxes[h]; };
  const Location outer = locate_ring_f(q, poly.rings[0], boxes(0));
  if (outer != Location::inside) return outer;
  for (size_t h = 1; h < poly.rings.size(); ++h) {
    const Location l = locate_ring_f(q, poly.rings[h], boxes(h));
    if (l == Location::boundary) return Location::boundary;
    if (l == Location::inside) return Location::outside;
  }
  return Location::inside;
}
DPoly make_dpoly(const Polygon& p) {
  DPoly d;
  auto ring = [&](const Ring& r) {
    std::vector<DPt> v;
    for (const Point2& q : r) v.push_back(dpt(q));
    std::vector<fk::FBox> eb;
    for (size_t i = 0; i < v.size(); ++i) eb.push_back(dpt_box(v[i], v[(i + 1) % v.size()]));
    d.rings.push_back(std::move(v));
    d.eboxes.push_back(std::move(eb));
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  d.box = dpt_box(d.rings[0][0], d.rings[0][0]);
  for (const DPt& q : d.rings[0]) {
    const DBox b = dpt_box(q, q);
    d.box = {std::min(d.box.x0, b.x0), std::min(d.box.y0, b.y0), std::max(d.box.x1, b.x1), std::max(d.box.y1, b.y1)};
  }
  return d;
}

struct FixedSet {
  const std::vector<Polygon>* polys;
  std::vector<DPoly> d;
  const Polygon* moving;
  DPoly dm;                                // the moving polygon at the origin
  std::vector<std::vector<Point2>> mids;   // exact edge midpoints of the moving rings, at the origin
  std::vector<PreparedPolygon> prep;       // the fixed polygons prepared once for the full direct test
};

FixedSet make_fixed_set(const std::vector<Polygon>& fixed, const Polygon& moving) {
  FixedSet fs{&fixed, {}, &moving, make_dpoly(moving), {}, {}};
  auto ring_mids = [&](const Ring& r) {
    std::vector<Point2> m;
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      m.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
    }
    fs.mids.push_back(std::move(m));
  };
  ring_mids(moving.outer);
  for (const Ring& h : moving.holes) ring_mids(h);
  for (const Polygon& p : fixed) fs.d.push_back(make_dpoly(p));
  for (const Polygon& p : fixed) fs.prep.push_back(prepare(p));
  return fs;
}

// Splits s and t at their intersection (filtered orientations on the segments' cached doubles).
void cut_pair(CSeg& s, CSeg& t, const DPt* ds, const DPt* dt) {
  const int o1 = orient_f(ds[0], ds[1], dt[0]), o2 = orient_f(ds[0], ds[1], dt[1]);
  if (o1 * o2 > 0) return;
  const int o3 = orient_f(dt[0], dt[1], ds[0]), o4 = orient_f(dt[0], dt[1], ds[1]);
  if (o3 * o4 > 0) return;
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const Point2 x = proper_crossing_point(s.a, s.b, t.a, t.b);
    s.cuts.push_back(x);
    t.cuts.push_back(x);
    return;
  }
  if (o1 == 0 && within(t.a, s)) s.cuts.push_back(t.a);
  if (o2 == 0 && within(t.b, s)) s.cuts.push_back(t.b);
  if (o3 == 0 && within(s.a, t)) t.cuts.push_back(s.a);
  if (o4 == 0 && within(s.b, t)) t.cuts.push_back(s.b);
}

thread_local size_t g_fallbacks = 0;  // full direct tests (stats only)

// int(fixed_k) ∩ int(moving + p) ≠ ∅ for some k? Certificates first (a proper edge crossing; a
// vertex or edge midpoint strictly inside the other polygon), then the full direct predicate.
bool overlaps_fast(const FixedSet& fs, const Point2& p) {
  const fk::FPoint fp = fk::approx(p);
  DPoly dm;
  {
    auto ring = [&](const Ring& r, const std::vector<DPt>& base) {
      std::vector<DPt> v;
      v.reserve(r.size());
      for (size_t i = 0; i < r.size(); ++i) v.push_back({&r[i], fk::translate(base[i].f, fp), &p});
      dm.rings.push_back(std::move(v));
    };
    ring(fs.moving->outer, fs.dm.rings[0]);
    for (size_t h = 0; h < fs.moving->holes.size(); ++h) ring(fs.moving->holes[h], fs.dm.rings[h + 1]);
    dm.box = dpt_box(dm.rings[0][0], dm.rings[0][0]);
    for (const DPt& q : dm.rings[0]) {
      const DBox b = dpt_box(q, q);
      dm.box = {std::min(dm.box.x0, b.x0), std::min(dm.box.y0, b.y0), std::max(dm.box.x1, b.x1), std::max(dm.box.y1, b.y1)};
    }
  }
  struct MEdge {
    const DPt *a, *b;
    DBox box;
    const Point2* mid;  // exact midpoint at the origin (translated lazily by p)
  };
  std::vector<MEdge> medges;
  for (size_t ri = 0; ri < dm.rings.size(); ++ri) {
    const auto& r = dm.rings[ri];
    for (size_t i = 0; i < r.size(); ++i)
      medges.push_back({&r[i], &r[(i + 1) % r.size()], dpt_box(r[i], r[(i + 1) % r.size()]), &fs.mids[ri][i]});
  }
  for (size_t k = 0; k < fs.d.size(); ++k) {
    const DPoly& f = fs.d[k];
    if (!dbox_meet(f.box, dm.box)) continue;
    for (const auto& r : f.rings)
      for (size_t i = 0; i < r.size(); ++i) {
        const DPt &a = r[i], &b = r[(i + 1) % r.size()];
        const DBox eb = dpt_box(a, b);
        if (!dbox_meet(eb, dm.box)) continue;
        for (const MEdge& m : medges) {
          if (!dbox_meet(eb, m.box)) continue;
          const int o1 = orient_f(a, b, *m.a), o2 = orient_f(a, b, *m.b);
          if (o1 * o2 >= 0) continue;
          const int o3 = orient_f(*m.a, *m.b, a), o4 = orient_f(*m.a, *m.b, b);
          if (o3 * o4 < 0) return true;
        }
      }
  }
  for (size_t k = 0; k < fs.d.size(); ++k) {
    const DPoly& f = fs.d[k];
    if (!dbox_meet(f.box, dm.box)) continue;
    for (const auto& r : dm.rings)
      for (const DPt& q : r)
        if (locate_f(q, f) == Location::inside) return true;
    for (const MEdge& m : medges) {
      if (!dbox_meet(m.box, f.box)) continue;
      const DPt q{m.mid, fk::midpoint(m.a->f, m.b->f), &p};
      if (locate_f(q, f) == Location::inside) return true;
    }
    for (const auto& r : f.rings)
      for (const DPt& q : r)
        if (locate_f(q, dm) == Location::inside) return true;
  }
  std::optional<Polygon> moved;  // the exact translate, only for the full direct test
  std::optional<PreparedPolygon> pm;
  for (size_t k = 0; k < fs.d.size(); ++k) {
    if (!dbox_meet(fs.d[k].box, dm.box)) continue;
    ++g_fallbacks;
    if (!moved) {
      moved = translated(*fs.moving, p);
      pm = prepare(*moved);
    }
    if (interiors_overlap(fs.prep[k], *pm, false)) return true;  // no witness needed
  }
  return false;
}

}  // namespace

void convolution_segments(const Polygon& a, const Polygon& m, bool reduced, std::vector<Segment2>& out) {
  std::vector<VertexCone> va, vm;
  std::vector<DirectedEdge> ea, em;
  collect(a, va, ea);
  collect(m, vm, em);
  for (const DirectedEdge& e : ea)
    for (const VertexCone& w : vm)
      if (!reduced || in_cone(e.d, w)) out.push_back({add(*e.a, *w.v), add(*e.b, *w.v)});
  for (const VertexCone& u : va)
    for (const DirectedEdge& f : em)
      if (!reduced || in_cone(f.d, u)) out.push_back({add(*u.v, *f.a), add(*u.v, *f.b)});
}

bool overlaps_any(const std::vector<Polygon>& fixed, const Polygon& moving, const Point2& p) {
  const Polygon moved = translated(moving, p);
  for (const Polygon& f : fixed)
    if (interiors_overlap(f, moved)) return true;
  return false;
}

void normalize_cracks(std::vector<Segment2>& edges, std::vector<Point2>& points) {
  edges = merge_collinear(std::move(edges));  // maximal, sorted (region.hpp)
  std::sort(points.begin(), points.end(), lex_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](const Point2& p) {
                                for (const Segment2& s : edges)
                                  if (on_segment(p, s.a, s.b)) return true;
                                return false;
                              }),
               points.end());
}

namespace {

// ---- crack recovery (docs/nfp_ifp.md §2) ----------------------------------------------------------
enum Status : char { unknown = -1, boundary = 0, overlap = 1, crack = 2 };

// Candidate segments (deduplicated, a lex< b) with their cuts, and the open set's side: bit 1 = O is
// locally on the left of a→b, bit 2 = on the left of b→a (0 when the input is not oriented).
struct Pieces {
  std::vector<CSeg> segs;
  std::vector<unsigned char> side;
};

Pieces make_pieces(std::vector<Segment2> raw, const std::vector<unsigned char>* raw_side, const Box2* clip) {
  struct RS {
    Segment2 s;
    unsigned char side;
  };
  std::vector<RS> rs;
  rs.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    Segment2& s = raw[i];
    if (clip && (std::max(s.a.x, s.b.x) < clip->min.x || std::min(s.a.x, s.b.x) > clip->max.x ||
                 std::max(s.a.y, s.b.y) < clip->min.y || std::min(s.a.y, s.b.y) > clip->max.y))
      continue;
    unsigned char side = raw_side ? (*raw_side)[i] : 0;
    if (lex_less(s.b, s.a)) {
      std::swap(s.a, s.b);
      side = static_cast<unsigned char>(((side & 1) << 1) | ((side & 2) >> 1));
    }
    rs.push_back({std::move(s), side});
  }
  std::sort(rs.begin(), rs.end(), [](const RS& p, const RS& q) {
    return lex_less(p.s.a, q.s.a) || (p.s.a == q.s.a && lex_less(p.s.b, q.s.b));
  });
  Pieces out;
  out.segs.reserve(rs.size());
  for (size_t i = 0; i < rs.size(); ++i) {
    if (!out.segs.empty() && out.segs.back().a == rs[i].s.a && out.segs.back().b == rs[i].s.b) {
      out.side.back() |= rs[i].side;
      continue;
    }
    const Segment2& s = rs[i].s;
    CSeg c{s.a, s.b, dbox(s.a, s.b), abs(s.b.x - s.a.x) >= abs(s.b.y - s.a.y), {}};
    c.cuts.push_back(c.a);
    c.cuts.push_back(c.b);
    out.segs.push_back(std::move(c));
    out.side.push_back(rs[i].side);
  }
  return out;
}

// Mutual intersections (sweep on the filter boxes), then every segment's cuts sorted along it.
void cut_all(std::vector<CSeg>& segs) {
  std::vector<size_t> order(segs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return segs[i].box.x0 < segs[j].box.x0; });
  std::vector<DPt> dp;
  dp.reserve(2 * segs.size());
  for (const CSeg& c : segs) {
    dp.push_back(dpt(c.a));
    dp.push_back(dpt(c.b));
  }
  for (size_t oi = 0; oi < order.size(); ++oi) {
    limits::checkpoint();  // issue #13: per-input budget
    CSeg& s = segs[order[oi]];
    for (size_t oj = oi + 1; oj < order.size() && segs[order[oj]].box.x0 <= s.box.x1; ++oj) {
      CSeg& t = segs[order[oj]];
      if (dbox_meet(s.box, t.box)) cut_pair(s, t, &dp[2 * order[oi]], &dp[2 * order[oj]]);
    }
  }
  for (CSeg& s : segs) {
    limits::checkpoint();
    auto key_less = [&](const Point2& p, const Point2& q) { return s.use_x ? p.x < q.x : p.y < q.y; };
    std::sort(s.cuts.begin(), s.cuts.end(), key_less);
    s.cuts.erase(std::unique(s.cuts.begin(), s.cuts.end()), s.cuts.end());
  }
}

// Status of open pieces: on ∂closure, or (off it, so in int(closure)) in O or a crack.
struct PieceClassifier {
  const std::function<bool(const Point2&)>& in_open_set;
  NfpStats* stats;
  std::vector<BEdge> bedges;

  PieceClassifier(const Nfp& out, const std::function<bool(const Point2&)>& f, NfpStats* st) : in_open_set(f), stats(st) {
    for (const Polygon& p : out.closure) {
      auto ring = [&](const Ring& r) {
        for (size_t i = 0; i < r.size(); ++i) bedges.push_back({&r[i], &r[(i + 1) % r.size()], dbox(r[i], r[(i + 1) % r.size()])});
      };
      ring(p.outer);
      for (const Ring& h : p.holes) ring(h);
    }
  }
  bool on_closure_boundary(const Point2& q) const {
    const DBox qb = dbox(q, q);
    for (const BEdge& e : bedges)
      if (dbox_meet(e.box, qb) && on_segment(q, *e.a, *e.b)) return true;
    return false;
  }
  Status piece(const Point2& p, const Point2& q) const {
    const Point2 mid{(p.x + q.x) / 2, (p.y + q.y) / 2};
    if (stats) ++stats->pieces;
    if (on_closure_boundary(mid)) return boundary;
    if (stats) ++stats->inside_pieces, ++stats->overlap_tests;
    return in_open_set(mid) ? overlap : crack;
  }
  bool point_in_open_set(const Point2& p) const {
    if (stats) ++stats->candidate_points, ++stats->overlap_tests;
    return in_open_set(p);
  }
};

// Unoriented input (ifp_hull, diff): every piece and every cut point is classified.
void classify_all(Nfp& out, std::vector<CSeg>& segs, const PieceClassifier& pc) {
  struct PointInfo {
    Point2 p;
    bool all_overlap;
  };
  std::vector<PointInfo> pts;
  for (CSeg& s : segs) {
    limits::checkpoint();  // issue #13: per-input budget
    std::vector<Status> st(s.cuts.size() - 1);
    for (size_t i = 0; i + 1 < s.cuts.size(); ++i) {
      st[i] = pc.piece(s.cuts[i], s.cuts[i + 1]);
      if (st[i] == crack) out.crack_edges.push_back({s.cuts[i], s.cuts[i + 1]});
    }
    for (size_t i = 0; i < s.cuts.size(); ++i) {
      const bool ok = (i == 0 || st[i - 1] == overlap) && (i + 1 == s.cuts.size() || st[i] == overlap);
      pts.push_back({s.cuts[i], ok});
    }
  }
  // a cut point all of whose incident pieces are in O lies in int(closure) (∂closure near it would
  // be made of incident pieces); it is a crack point iff no overlap there
  std::sort(pts.begin(), pts.end(), [](const PointInfo& a, const PointInfo& b) { return lex_less(a.p, b.p); });
  for (size_t i = 0; i < pts.size();) {
    limits::checkpoint();  // issue #13: per-input budget
    size_t j = i;
    bool ok = true;
    for (; j < pts.size() && pts[j].p == pts[i].p; ++j)
      if (!pts[j].all_overlap) ok = false;
    if (ok && !pc.point_in_open_set(pts[i].p)) out.crack_points.push_back(pts[i].p);
    i = j;
  }
}

// ---- oriented input: classify only where cracks can be (issue #12) --------------------------------
// Each candidate segment carries the side on which O lies locally (the left of a reduced-convolution
// segment, oriented like its polygon edge). At a point q ∉ O every contact's open overlap cone lies in
// the union of the open left half-planes of the segments through q (docs/nfp_ifp.md §2.6). Hence
//  * a crack piece (no cut inside: every segment through it is collinear) is covered by segments of
//    BOTH orientations: only coincident antiparallel segments are classified;
//  * an isolated crack point is a cut point whose oriented segment directions positively span the
//    plane (not all in one closed half-plane): only those are tested.

// param along a segment's line, increasing from a to b (a lex< b: dx > 0, or dx = 0 and dy > 0)
inline const Rational& line_param(const CSeg& s, const Point2& p) { return s.a.x != s.b.x ? p.x : p.y; }

void crack_edges_oriented(Nfp& out, const Pieces& pcs, const std::vector<Vec>& dir, const PieceClassifier& pc) {
  const std::vector<CSeg>& segs = pcs.segs;
  // runs of parallel segments (all directions lie in the half-plane dx > 0 or dx = 0, dy > 0)
  std::vector<size_t> order;
  for (size_t i = 0; i < segs.size(); ++i) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return cross_sign(dir[i], dir[j]) > 0; });
  for (size_t r0 = 0; r0 < order.size();) {
    size_t r1 = r0 + 1;
    unsigned char sides = pcs.side[order[r0]];
    while (r1 < order.size() && cross_sign(dir[order[r0]], dir[order[r1]]) == 0) sides |= pcs.side[order[r1++]];
    if (sides != 3) {
      r0 = r1;
      continue;
    }
    // lines of the run: exact offset cross(d0, a)
    const Vec& d0 = dir[order[r0]];
    std::vector<std::pair<Rational, size_t>> lines;
    for (size_t k = r0; k < r1; ++k) {
      const CSeg& s = segs[order[k]];
      lines.push_back({d0.x * s.a.y - d0.y * s.a.x, order[k]});
    }
    std::sort(lines.begin(), lines.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
    for (size_t l0 = 0; l0 < lines.size();) {
      limits::checkpoint();
      size_t l1 = l0 + 1;
      unsigned char ls = pcs.side[lines[l0].second];
      while (l1 < lines.size() && lines[l1].first == lines[l0].first) ls |= pcs.side[lines[l1++].second];
      if (ls == 3) {
        // union of the closed parameter intervals of each orientation, then their intersection
        auto cover = [&](unsigned char bit) {
          std::vector<std::pair<Rational, Rational>> iv;
          for (size_t k = l0; k < l1; ++k) {
            const CSeg& s = segs[lines[k].second];
            if (pcs.side[lines[k].second] & bit) iv.push_back({line_param(s, s.a), line_param(s, s.b)});
          }
          std::sort(iv.begin(), iv.end());
          std::vector<std::pair<Rational, Rational>> u;
          for (auto& x : iv)
            if (!u.empty() && x.first <= u.back().second) u.back().second = std::max(u.back().second, x.second);
            else u.push_back(std::move(x));
          return u;
        };
        const auto c1 = cover(1), c2 = cover(2);
        std::vector<std::pair<Rational, Rational>> both;
        for (size_t i = 0, j = 0; i < c1.size() && j < c2.size();) {
          const Rational lo = std::max(c1[i].first, c2[j].first), hi = std::min(c1[i].second, c2[j].second);
          if (lo < hi) both.push_back({lo, hi});
          if (c1[i].second < c2[j].second) ++i;
          else ++j;
        }
        // the pieces inside `both` (collinear overlapping segments share their pieces there)
        std::vector<Segment2> cand;
        for (size_t k = l0; k < l1 && !both.empty(); ++k) {
          const CSeg& s = segs[lines[k].second];
          for (size_t i = 0; i + 1 < s.cuts.size(); ++i) {
            const Rational m = (line_param(s, s.cuts[i]) + line_param(s, s.cuts[i + 1])) / 2;
            auto it = std::upper_bound(both.begin(), both.end(), m, [](const Rational& v, const auto& b) { return v < b.first; });
            if (it != both.begin() && m < std::prev(it)->second) cand.push_back({s.cuts[i], s.cuts[i + 1]});
          }
        }
        std::sort(cand.begin(), cand.end(), [](const Segment2& p, const Segment2& q) {
          return lex_less(p.a, q.a) || (p.a == q.a && lex_less(p.b, q.b));
        });
        cand.erase(std::unique(cand.begin(), cand.end(), [](const Segment2& p, const Segment2& q) { return p.a == q.a && p.b == q.b; }),
                   cand.end());
        for (const Segment2& c : cand)
          if (pc.piece(c.a, c.b) == crack) out.crack_edges.push_back(c);
      }
      l0 = l1;
    }
    r0 = r1;
  }
}

// Do the oriented directions (dir[s] for side bit 1, −dir[s] for bit 2) lie in one closed half-plane?
// (If they do, some direction u has every other one at a cross sign ≥ 0 from it.)
bool in_closed_half_plane(const std::vector<std::pair<const Vec*, int>>& d) {
  for (const auto& u : d) {
    bool all_left = true;
    for (const auto& v : d)
      if (u.second * v.second * cross_sign(*u.first, *v.first) < 0) {
        all_left = false;
        break;
      }
    if (all_left) return true;
  }
  return false;
}

// FNV-1a over the limbs of the canonical numerators and denominators: equal points, equal hashes.
std::uint64_t point_hash(const Point2& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](mpz_srcptr z) {
    h = (h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(z->_mp_size))) * 1099511628211ull;
    for (size_t i = 0, n = mpz_size(z); i < n; ++i) h = (h ^ static_cast<std::uint64_t>(mpz_getlimbn(z, i))) * 1099511628211ull;
  };
  mix(p.x.get_num_mpz_t());
  mix(p.x.get_den_mpz_t());
  mix(p.y.get_num_mpz_t());
  mix(p.y.get_den_mpz_t());
  return h;
}

void crack_points_oriented(Nfp& out, const Pieces& pcs, const std::vector<Vec>& dir, const PieceClassifier& pc) {
  const std::vector<CSeg>& segs = pcs.segs;
  struct At {
    const Point2* p;
    size_t seg, cut;
    std::uint64_t h;  // hash of the exact point
  };
  std::vector<At> at;
  for (size_t s = 0; s < segs.size(); ++s)
    for (size_t i = 0; i < segs[s].cuts.size(); ++i) at.push_back({&segs[s].cuts[i], s, i, point_hash(segs[s].cuts[i])});
  // group equal points: by hash, exact order only on equal hashes (issue #12: sorting every cut point
  // by lex_less cost cross-multiplications; the crack points are sorted by normalize_cracks anyway)
  std::sort(at.begin(), at.end(), [](const At& a, const At& b) { return a.h < b.h || (a.h == b.h && lex_less(*a.p, *b.p)); });
  std::vector<std::vector<Status>> st(segs.size());
  auto piece_status = [&](size_t s, size_t i) {
    if (st[s].empty()) st[s].assign(segs[s].cuts.size() - 1, unknown);
    if (st[s][i] == unknown) st[s][i] = pc.piece(segs[s].cuts[i], segs[s].cuts[i + 1]);
    return st[s][i];
  };
  std::vector<std::pair<const Vec*, int>> d;
  for (size_t i = 0; i < at.size();) {
    limits::checkpoint();  // issue #13: per-input budget
    size_t j = i;
    while (j < at.size() && *at[j].p == *at[i].p) ++j;
    if (j - i >= 2) {
      d.clear();
      for (size_t k = i; k < j; ++k) {
        if (pcs.side[at[k].seg] & 1) d.push_back({&dir[at[k].seg], 1});
        if (pcs.side[at[k].seg] & 2) d.push_back({&dir[at[k].seg], -1});
      }
      if (d.size() >= 3 && !in_closed_half_plane(d) && !pc.point_in_open_set(*at[i].p)) {
        bool ok = true;  // every incident piece in O: then the point lies in int(closure)
        for (size_t k = i; k < j && ok; ++k) {
          const size_t s = at[k].seg, c = at[k].cut;
          if (c > 0 && piece_status(s, c - 1) != overlap) ok = false;
          if (ok && c + 1 < segs[s].cuts.size() && piece_status(s, c) != overlap) ok = false;
        }
        if (ok) out.crack_points.push_back(*at[i].p);
      }
    }
    i = j;
  }
}

void recover_impl(Nfp& out, std::vector<Segment2> raw, const std::vector<unsigned char>* raw_side,
                  const std::function<bool(const Point2&)>& in_open_set, NfpStats* stats, const Box2* clip) {
  Pieces pcs = make_pieces(std::move(raw), raw_side, clip);
  if (stats) stats->segments = pcs.segs.size();
  const auto t0 = std::chrono::steady_clock::now();
  cut_all(pcs.segs);
  const auto t1 = std::chrono::steady_clock::now();
  if (stats) stats->t_cuts += std::chrono::duration<double>(t1 - t0).count();
  const PieceClassifier pc(out, in_open_set, stats);
  if (!raw_side) {
    classify_all(out, pcs.segs, pc);
  } else {
    std::vector<Vec> dir;
    dir.reserve(pcs.segs.size());
    for (const CSeg& s : pcs.segs) dir.push_back(make_vec(s.a, s.b));
    crack_edges_oriented(out, pcs, dir, pc);
    crack_points_oriented(out, pcs, dir, pc);
  }
  normalize_cracks(out.crack_edges, out.crack_points);
  if (stats) stats->t_classify += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
}

}  // namespace

void recover_cracks(Nfp& out, std::vector<Segment2> raw, const std::function<bool(const Point2&)>& in_open_set,
                    NfpStats* stats, const Box2* clip) {
  recover_impl(out, std::move(raw), nullptr, in_open_set, stats, clip);
}

namespace {

// ---- convex fast path (issue #8 "Benchmarks", issue #12 goal 1; docs/nfp_ifp.md §2.7) -------------
// A hole-free validated polygon (CCW, simple) is convex iff no vertex turns right (exact signs); a
// straight vertex must not reverse (no spike), and convex_sum checks that the ring winds once.
bool convex_hole_free(const Polygon& p) {
  if (!p.holes.empty()) return false;
  const Ring& r = p.outer;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2 &a = r[(i + n - 1) % n], &b = r[i], &c = r[(i + 1) % n];
    const int o = orientation(a, b, c);
    if (o < 0) return false;
    if (o == 0 && sgn((b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y)) <= 0) return false;
  }
  return true;
}

// Angle of a non-zero vector in [0, 2π): half 0 = [0, π), half 1 = [π, 2π).
int half_of(const Vec& v) { return (sgn(v.y) > 0 || (sgn(v.y) == 0 && sgn(v.x) > 0)) ? 0 : 1; }
// sign of angle(u) − angle(w), exact (same half: the angles differ by less than π)
int angle_cmp(const Vec& u, const Vec& w) {
  const int hu = half_of(u), hw = half_of(w);
  if (hu != hw) return hu < hw ? -1 : 1;
  return -cross_sign(u, w);
}

// Edge vectors of a convex CCW ring from its bottom-left vertex (lexicographic (y, x) minimum): their
// angles increase in [0, 2π) (the outgoing edge there points into [0, π), the incoming into (π, 2π)).
size_t bottom_left_index(const Ring& r) {
  size_t s = 0;
  for (size_t i = 1; i < r.size(); ++i)
    if (bottom_left_less(r[i], r[s])) s = i;
  return s;
}
std::vector<Vec> edges_from(const Ring& r, size_t s) {
  std::vector<Vec> e;
  e.reserve(r.size());
  for (size_t k = 0; k < r.size(); ++k) e.push_back(make_vec(r[(s + k) % r.size()], r[(s + k + 1) % r.size()]));
  return e;
}
// the angles never decrease along the sequence: the ring turns through 2π exactly once
bool winds_once(const std::vector<Vec>& e) {
  for (size_t k = 0; k + 1 < e.size(); ++k)
    if (angle_cmp(e[k], e[k + 1]) > 0) return false;
  return true;
}

// A ⊕ M for convex hole-free A, M: the edge sequences merged by angle (equal angles summed, runs of
// one direction merged), from a_bl + m_bl. The ring is CCW, starts at its bottom-left vertex and has
// no straight vertex: the vertex set CGAL's sum has after drop_collinear.
// Empty when a ring does not wind once (not convex: the general path decides).
std::optional<Polygon> convex_sum(const Polygon& a, const Polygon& m) {
  const size_t sa = bottom_left_index(a.outer), sm = bottom_left_index(m.outer);
  const std::vector<Vec> ea = edges_from(a.outer, sa), em = edges_from(m.outer, sm);
  if (!winds_once(ea) || !winds_once(em)) return std::nullopt;
  std::vector<Vec> e;
  e.reserve(ea.size() + em.size());
  auto push = [&](Vec v) {
    if (!e.empty() && cross_sign(e.back(), v) == 0 && dot_sign(e.back(), v) > 0) {
      e.back() = vec_of(e.back().x + v.x, e.back().y + v.y);
      return;
    }
    e.push_back(std::move(v));
  };
  for (size_t i = 0, j = 0; i < ea.size() || j < em.size();) {
    const int c = i == ea.size() ? 1 : j == em.size() ? -1 : angle_cmp(ea[i], em[j]);
    if (c < 0) push(ea[i++]);
    else if (c > 0) push(em[j++]);
    else {
      push(vec_of(ea[i].x + em[j].x, ea[i].y + em[j].y));
      ++i, ++j;
    }
  }
  Polygon out;
  out.outer.reserve(e.size());
  Point2 v = add(a.outer[sa], m.outer[sm]);
  for (size_t k = 0; k + 1 < e.size(); ++k) {
    Point2 next{v.x + e[k].x, v.y + e[k].y};
    out.outer.push_back(std::move(v));
    v = std::move(next);
  }
  out.outer.push_back(v);
  if (e.size() < 3 || Point2{v.x + e.back().x, v.y + e.back().y} != out.outer.front())
    throw Error(ErrorCode::internal, "convex_sum: the merged edge sequence does not close");
  return out;
}

Nfp nfp_of_set_impl(const std::vector<Polygon>& fixed, const Polygon& moving, NfpStats* stats, const Box2* clip,
                     bool classify_all_pieces) {
  const Polygon m = reflected(moving);
  Nfp out;
  // convex A and B: int(A ⊕ −B) = int A ⊕ int(−B), so O is the interior of the closure and there is
  // no crack and no isolated point; the recovery is skipped (the classify-all path keeps it: the tests' oracle)
  if (!classify_all_pieces && fixed.size() == 1 && convex_hole_free(fixed[0]) && convex_hole_free(m)) {
    const auto tc = std::chrono::steady_clock::now();
    std::optional<Polygon> sum = convex_sum(fixed[0], m);
    if (sum) {
      out.closure.push_back(std::move(*sum));
      if (stats) stats->t_closure += std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
      return out;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  out.closure = minkowski_closure(fixed, m);
  const auto t1 = std::chrono::steady_clock::now();
  // reduced-convolution segments of every fixed polygon carry ∂O and the cracks
  std::vector<Segment2> raw;
  for (const Polygon& f : fixed) convolution_segments(f, m, true, raw);
  const FixedSet fs = make_fixed_set(fixed, moving);
  if (stats) {
    stats->t_closure += std::chrono::duration<double>(t1 - t0).count();
    stats->t_segments += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  const size_t f0 = g_fallbacks;
  // every reduced-convolution segment has O locally on its left (it runs like its polygon edge)
  const std::vector<unsigned char> side(raw.size(), 1);
  recover_impl(out, std::move(raw), classify_all_pieces ? nullptr : &side,
               [&](const Point2& p) { return overlaps_fast(fs, p); }, stats, clip);
  if (stats) stats->full_tests += g_fallbacks - f0;
  return out;
}

}  // namespace

Nfp nfp_of_set(const std::vector<Polygon>& fixed, const Polygon& moving, NfpStats* stats, const Box2* clip) {
  return nfp_of_set_impl(fixed, moving, stats, clip, false);
}
Nfp nfp_of_set_classify_all(const std::vector<Polygon>& fixed, const Polygon& moving, NfpStats* stats) {
  return nfp_of_set_impl(fixed, moving, stats, nullptr, true);
}

}  // namespace detail

Nfp nfp(const Polygon& fixed, const Polygon& moving) {
  Nfp n = detail::nfp_of_set({fixed}, moving);
  Region r{std::move(n.closure), {}, {}};
  canonicalize(r);  // rings start at their bottom-left vertex, polygons sorted: byte-identical output
  n.closure = std::move(r.faces);
  return n;
}

bool in_overlap_locus(const Nfp& n, const Point2& p) {
  bool inside = false;
  for (const Polygon& c : n.closure)
    if (locate(p, c) == Location::inside) {
      inside = true;
      break;
    }
  if (!inside) return false;
  for (const Segment2& s : n.crack_edges)
    if (on_segment(p, s.a, s.b)) return false;
  for (const Point2& q : n.crack_points)
    if (q == p) return false;
  return true;
}

}  // namespace packoracle
