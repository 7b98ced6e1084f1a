// Exact layout certification (issue #3; docs/certify2d.md §2–§5).
// Verdicts come from exact predicates on the exact input (predicates.hpp) behind a certified
// floating-point filter (filter.hpp); Booleans (booleans.hpp) only compute the REPORTED areas of
// violations. Non-quarter-turn rotations use MPFR enclosures (rotation.cpp) and may be undecided.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <mpfr.h>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/certify2d/filter.hpp"
#include "src/geom2d/internal.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle::certify {

using detail::BoundaryRelation;
using detail::FBox;
using detail::FPoly;

namespace {

// The candidate interior points: on the middle line of each slab between consecutive vertex
// y's, the midpoint of each interval (x_{2m}, x_{2m+1}) — strictly inside by the even-odd rule.
// Exact, no iteration cap (issue #14 item 7). The first one is packoracle::interior_point(p).
std::vector<Point2> interior_candidates(const Polygon& p) {
  const std::vector<Rational> ys = packoracle::detail::vertex_ys(p);
  std::vector<Point2> out;
  for (size_t k = 0; k + 1 < ys.size(); ++k) {
    const Rational y0 = (ys[k] + ys[k + 1]) / 2;
    const std::vector<Rational> xs = packoracle::detail::crossings_at(p, y0);
    if (xs.size() % 2 != 0) throw Error(ErrorCode::internal, "interior_candidates: odd number of crossings");
    for (size_t m = 0; m + 1 < xs.size(); m += 2) out.push_back({(xs[m] + xs[m + 1]) / 2, y0});
  }
  return out;
}

Rational boundary_distance2(const Point2& w, const Polygon& p) {
  std::optional<Rational> best;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      Rational d = squared_distance(w, r[i], r[(i + 1) % r.size()]);
      if (!best || d < *best) best = d;
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return *best;
}

// The interior candidate farthest from the boundary of p (first of equals: deterministic).
Point2 deepest_interior_point(const Polygon& p) {
  std::optional<Point2> best;
  Rational best_d2 = -1;
  for (const Point2& c : interior_candidates(p)) {
    const Rational d2 = boundary_distance2(c, p);
    if (d2 > best_d2) best_d2 = d2, best = c;
  }
  if (!best) throw Error(ErrorCode::internal, "deepest_interior_point: polygon without area");
  return *best;
}

// min squared distance between the boundaries (all rings) of two polygons
Rational boundaries_distance2(const Polygon& a, const Polygon& b) {
  std::vector<std::pair<const Point2*, const Point2*>> ea, eb;
  auto edges = [](const Polygon& p, auto& out) {
    auto ring = [&](const Ring& r) {
      for (size_t i = 0; i < r.size(); ++i) out.push_back({&r[i], &r[(i + 1) % r.size()]});
    };
    ring(p.outer);
    for (const Ring& h : p.holes) ring(h);
  };
  edges(a, ea);
  edges(b, eb);
  std::optional<Rational> best;
  for (const auto& e : ea)
    for (const auto& f : eb) {
      Rational d = squared_distance(*e.first, *e.second, *f.first, *f.second);
      if (!best || d < *best) best = d;
      if (*best == 0) return 0;
    }
  return *best;
}

Polygon ring_polygon(const Ring& r) {
  Polygon p;
  p.outer = r;
  if (sgn(twice_signed_area(p.outer)) < 0) std::reverse(p.outer.begin(), p.outer.end());
  return p;
}

// --- enclosures of figures measured on midpoint polygons (issue #14 item 1; §3) -----------------
// The true item A' is the image of the midpoint polygon A under a map moving no point more than
// r, so A Δ A' lies within distance r of ∂A; its area is at most Σ over the edges of the stadium
// area 2r·len + πr² ≤ 2r(|dx| + |dy|) + 4r². Areas of A' ∩ X, A' \ X, unions then lie within that
// slack of the midpoint figure; distances within r (Hausdorff distance of A and A' is ≤ r).
using Encl = Enclosure;

Rational boundary_band_area(const Polygon& p, const Rational& r) {
  Rational s = 0;
  auto ring = [&](const Ring& q) {
    for (size_t i = 0; i < q.size(); ++i) {
      const Point2 &a = q[i], &b = q[(i + 1) % q.size()];
      s += 2 * r * (abs(b.x - a.x) + abs(b.y - a.y)) + 4 * r * r;
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return s;
}

// True area in [a − slack, a + slack] ∩ [0, cap].
Encl area_encl(const Rational& a, const Rational& slack, const Rational& cap) {
  Encl e{a - slack, a + slack};
  if (e.lower < 0) e.lower = 0;
  if (e.upper > cap) e.upper = cap;
  return e;
}

// d2 = squared distance on midpoint polygons, R = sum of the radii: the true distance is in
// [√d2 − R, √d2 + R]; √d2 is enclosed with MPFR directed rounding (dyadic endpoints).
Encl dist2_encl(const Rational& d2, const Rational& R, int bits) {
  const mpfr_prec_t prec = bits + 64;
  mpfr_t lo, hi;
  mpfr_init2(lo, prec);
  mpfr_init2(hi, prec);
  mpfr_set_q(lo, d2.get_mpq_t(), MPFR_RNDD);
  mpfr_sqrt(lo, lo, MPFR_RNDD);
  mpfr_set_q(hi, d2.get_mpq_t(), MPFR_RNDU);
  mpfr_sqrt(hi, hi, MPFR_RNDU);
  Rational dlo, dhi;
  mpfr_get_q(dlo.get_mpq_t(), lo);
  mpfr_get_q(dhi.get_mpq_t(), hi);
  mpfr_clear(lo);
  mpfr_clear(hi);
  dlo -= R;
  if (dlo < 0) dlo = 0;
  dhi += R;
  return {dlo * dlo, dhi * dhi};
}

struct Placed {
  PlacedShape ps;
  Rational slack = 0;  // area slack of the midpoint polygon (0 when exact)
  FPoly f;  // of ps.polygon (used only when exact)
  FBox box;  // conservative, grown by the radius
  Rational area;
  std::string id;
};

struct PairResult {
  bool overlap = false, meet = false;
  std::optional<Point2> witness;
};

// Exact relation of two exact polygons: filter first, exact predicates when it cannot decide.
PairResult exact_pair(const Polygon& A, const FPoly& fA, const Polygon& B, const FPoly& fB) {
  PairResult r;
  const BoundaryRelation rel = detail::boundary_relation(fA, fB);
  if (rel == BoundaryRelation::disjoint) {
    // boundaries disjoint: either nested (one outer vertex strictly inside the other) or apart;
    // a vertex in a hole of the other polygon is "outside" (part-in-part is legal).
    // (filtered first: a vertex of one is off the other's boundary here, docs/filtered_kernel.md §11)
    auto inside = [](const Point2& p, const fk::FPoint& fp, const Polygon& P, const FPoly& fP) {
      const int f = detail::locate_off_boundary(fp, fP);
      return f == fk::kUnknown ? locate(p, P) == Location::inside : f == 1;
    };
    if (!inside(A.outer[0], fA.v[0], B, fB) && !inside(B.outer[0], fB.v[0], A, fA)) return r;
  }
  if (rel == BoundaryRelation::unknown) {
    r.witness = interiors_overlap(A, B);
    r.overlap = r.witness.has_value();
    r.meet = r.overlap || intersects(A, B);
    return r;
  }
  r.witness = interiors_overlap(A, B);
  if (!r.witness) throw Error(ErrorCode::internal, "certify: filter found an overlap the exact test did not");
  r.overlap = r.meet = true;
  return r;
}

void verify_inside_both(const Point2& w, const Polygon& a, const Polygon& b, const char* what) {
  if (locate(w, a) != Location::inside || locate(w, b) != Location::inside)
    throw Error(ErrorCode::internal, std::string("certify: ") + what + " witness is not interior to both");
}


struct Container2 {
  const Container* c;
  Polygon outer;  // outer ring only
  FPoly f_outer;
  std::vector<Polygon> holes;  // CCW
  std::vector<FPoly> f_holes;
  std::vector<FPoly> f_zones;
  Box2 rect;  // when is_rectangle
  FBox rect_in;  // inner doubles of rect: rect_in.x0 ≥ rect.min.x, rect_in.x1 ≤ rect.max.x, ... (filter)
  Rational area;
};

}  // namespace

namespace {

// The state shared by the checks of one certification: the prepared containers and placed items,
// and the Report the checks append their typed records to (issue #9: one function per check).
struct Run {
  const Layout& L;
  const Options& opt;
  Report& rep;
  std::vector<Container2> C;
  std::vector<Placed> P;
  std::vector<bool> contained;  // inside the container, off every hole and forbidden zone
  Rational max_overlap = 0, max_overlap_hi = 0;  // enclosure over the decided overlapping pairs
  bool max_overlap_inexact = false;
  bool any_infeasible = false;

  void violate(Violation v) {
    any_infeasible = true;
    rep.violations.push_back(std::move(v));
  }
  void undecide(Undecided u) {
    ++rep.undecided_checks;
    rep.undecided.push_back(std::move(u));
  }
  size_t size() const { return P.size(); }
};

void prepare_containers(Run& run) {
  const Layout& L = run.L;
  std::vector<Container2>& C = run.C;
  C.resize(L.containers.size());
  for (size_t k = 0; k < C.size(); ++k) {
    const Container& c = L.containers[k];
    C[k].c = &c;
    C[k].outer.outer = c.shape.outer;
    C[k].f_outer = detail::make_fpoly(C[k].outer);
    for (const Ring& h : c.shape.holes) {
      C[k].holes.push_back(ring_polygon(h));
      C[k].f_holes.push_back(detail::make_fpoly(C[k].holes.back()));
    }
    for (const Zone& z : c.zones) C[k].f_zones.push_back(detail::make_fpoly(z.shape));
    C[k].rect = bounding_box(c.shape);
    C[k].rect_in = {fk::upper(C[k].rect.min.x), fk::upper(C[k].rect.min.y), fk::lower(C[k].rect.max.x), fk::lower(C[k].rect.max.y)};
    C[k].area = area(c.shape);
  }
}

// k when deg is a multiple of 90 (k quarter turns, 0..3), else -1: integers without GMP division.
int quarter_turns(const Rational& deg) {
  if (deg.get_den() == 1 && deg.get_num().fits_slong_p()) {
    const long d = ((deg.get_num().get_si() % 360) + 360) % 360;
    return d % 90 == 0 ? static_cast<int>(d / 90) : -1;
  }
  const Rational q = reduce_degrees(deg) / 90;
  return q.get_den() == 1 ? static_cast<int>(q.get_num().get_si()) : -1;
}

// Places every item (exactly, or under an enclosure: an InexactRotation record). Per item type,
// the area and the FPoly of the unplaced shape are computed once (issue #12 goal B).
void place_items(Run& run) {
  const Layout& L = run.L;
  Report& rep = run.rep;
  const size_t n = L.placements.size();
  std::vector<Placed>& P = run.P;
  P.resize(n);
  std::vector<std::optional<Rational>> item_area(L.items.size());
  std::vector<std::optional<FPoly>> item_f(L.items.size());
  for (size_t i = 0; i < n; ++i) {
    limits::checkpoint();  // issue #13: per-input budget
    const Placement& pl = L.placements[i];
    if (pl.container >= run.C.size()) throw Error(ErrorCode::invalid_argument, "placement names an unknown container", static_cast<long>(i));
    if (pl.placed) {
      P[i].ps.polygon = *pl.placed;
      P[i].area = area(*pl.placed);
      P[i].id = std::to_string(i);
      P[i].f = detail::make_fpoly(P[i].ps.polygon);
    } else {
      if (pl.item >= L.items.size()) throw Error(ErrorCode::invalid_argument, "placement names an unknown item", static_cast<long>(i));
      const ItemType& it = L.items[pl.item];
      P[i].ps = place(it.shape, pl.rotation_deg, pl.translation, run.opt.mpfr_bits);
      if (!item_area[pl.item]) item_area[pl.item] = area(it.shape);
      P[i].area = *item_area[pl.item];  // rotation-invariant, exact even for enclosed rotations
      P[i].id = it.id;
      if (!P[i].ps.exact) rep.inexact_rotations.push_back({i, it.id, pl.rotation_deg, P[i].ps.enclosure_width, P[i].ps.radius});
      const int k = P[i].ps.exact ? quarter_turns(pl.rotation_deg) : -1;
      if (k >= 0) {
        if (!item_f[pl.item]) item_f[pl.item] = detail::make_fpoly(it.shape);
        P[i].f = detail::placed_fpoly(*item_f[pl.item], k, fk::approx(pl.translation));
      } else {
        P[i].f = detail::make_fpoly(P[i].ps.polygon);
      }
    }
    if (!P[i].ps.exact) P[i].slack = boundary_band_area(P[i].ps.polygon, P[i].ps.radius);
    P[i].box = fk::grow(P[i].f.box, fk::upper(P[i].ps.radius));  // outward (issue #14)
    rep.figure.placed_container.push_back(pl.container);
  }
  for (const Container2& c : run.C) rep.figure.containers.push_back(c.c->shape);
}

// --- demand, stock, orientation ------------------------------------------------------------------
void check_demand(Run& run) {
  const Layout& L = run.L;
  const long n = static_cast<long>(L.placements.size());
  if (L.demand_rule == DemandRule::exact) {
    std::vector<long> count(L.items.size(), 0);
    for (const Placement& pl : L.placements)
      if (pl.item < L.items.size()) ++count[pl.item];
    for (size_t t = 0; t < L.items.size(); ++t)
      if (count[t] != L.items[t].demand) {
        ++run.rep.demand_violations;
        run.violate(DemandViolation{DemandRule::exact, L.items[t].id, L.items[t].demand, count[t]});
      }
  } else if (L.max_total_items && n > *L.max_total_items) {
    ++run.rep.demand_violations;
    run.violate(DemandViolation{DemandRule::at_most, "", *L.max_total_items, n});
  }
}

void check_stock(Run& run) {
  const Layout& L = run.L;
  if (L.kind != LayoutKind::bins) return;
  // a bin counts once per layout; Layout::containers holds one entry per used bin copy
  std::map<std::string, long> per_id;
  for (const Container& c : L.containers) ++per_id[c.id];
  for (const Container& c : L.containers)
    if (c.stock >= 0 && per_id[c.id] > c.stock) {
      run.violate(StockViolation{c.id, c.stock, per_id[c.id]});
      per_id[c.id] = -1;  // report once
    }
}

void check_orientations(Run& run) {
  const Layout& L = run.L;
  for (size_t i = 0; i < L.placements.size(); ++i) {
    const Placement& pl = L.placements[i];
    if (pl.placed || !L.items[pl.item].orientations) continue;
    const Rational r = reduce_degrees(pl.rotation_deg);
    bool ok = false;
    for (const Rational& a : *L.items[pl.item].orientations) ok = ok || a == r;
    if (!ok) {
      ++run.rep.orientation_violations;
      run.violate(OrientationViolation{i, run.P[i].id, pl.rotation_deg, r, *L.items[pl.item].orientations});
    }
  }
}

// --- containment, holes, quality zones, margin of item i (§2.3) ------------------------------------
enum class Inside { yes, no, unsure };

// 1. inside the outer ring? Returns the decision used by the hole / zone / margin checks.
Inside check_containment(Run& run, size_t i) {
  const Container2& c = run.C[run.L.placements[i].container];
  const Placed& Pi = run.P[i];
  const Polygon& A = Pi.ps.polygon;
  const Rational& r = Pi.ps.radius;
  const bool exact = Pi.ps.exact;
  Inside inside = Inside::unsure;
  if (c.c->is_rectangle && Pi.box.x0 >= c.rect_in.x0 && Pi.box.y0 >= c.rect_in.y0 && Pi.box.x1 <= c.rect_in.x1 &&
      Pi.box.y1 <= c.rect_in.y1) {
    inside = Inside::yes;  // filter: the outward box, grown by r, lies in the rectangle (docs/filtered_kernel.md §11)
  } else if (c.c->is_rectangle) {
    const Box2 b = bounding_box(A);
    if (b.min.x - r >= c.rect.min.x && b.max.x + r <= c.rect.max.x && b.min.y - r >= c.rect.min.y &&
        b.max.y + r <= c.rect.max.y)
      inside = Inside::yes;
    else if (exact)
      inside = Inside::no;
  } else if (exact) {
    const BoundaryRelation rel = detail::boundary_relation(Pi.f, c.f_outer);
    if (rel == BoundaryRelation::disjoint)
      inside = locate(A.outer[0], c.outer) == Location::inside ? Inside::yes : Inside::no;
    else if (rel == BoundaryRelation::crossing)
      inside = Inside::no;
    else
      inside = contains(c.outer, A) ? Inside::yes : Inside::no;
  } else {
    if (contains(c.outer, A) && boundaries_distance2(A, c.outer) > r * r) inside = Inside::yes;
  }
  if (inside == Inside::yes) return inside;
  // area outside and a witness strictly inside the item and strictly outside the outer ring
  std::vector<Polygon> pieces = difference({A}, {c.outer});
  std::optional<Point2> w;
  Rational out_area = 0;
  const Polygon* best = nullptr;
  Rational best_area = -1;
  for (const Polygon& q : pieces) {
    const Rational a = area(q);
    out_area += a;
    if (a > best_area) best_area = a, best = &q;
  }
  if (best) w = exact ? interior_point(*best) : deepest_interior_point(*best);
  bool decided = inside == Inside::no;
  if (!exact && w && locate(*w, c.outer) == Location::outside && boundary_distance2(*w, A) > r * r)
    decided = true;  // the witness stays interior to the item for every rotation in the enclosure
  if (decided) {
    if (!w) throw Error(ErrorCode::internal, "certify: outside item without an outside piece");
    if (locate(*w, A) != Location::inside || locate(*w, c.outer) != Location::outside)
      throw Error(ErrorCode::internal, "certify: outside witness failed verification");
    ++run.rep.container_violations;
    OutsideViolation v;
    v.item = i;
    v.item_id = Pi.id;
    if (run.L.kind == LayoutKind::bins) v.bin = run.L.placements[i].container;
    v.area_outside = exact ? Measure(out_area) : Measure(area_encl(out_area, Pi.slack, Pi.area));
    v.witness = *w;
    for (const Polygon& q : pieces) run.rep.figure.outside_regions.push_back(q);
    run.rep.figure.witnesses.push_back(*w);
    run.violate(std::move(v));
  } else {
    run.undecide({UndecidedCheck::containment, {i}, {Pi.id}, std::nullopt, std::nullopt,
                  "the item's boundary is within the rotation band of the container boundary", r, std::nullopt});
  }
  return inside;
}

// 2. sheet holes (defects): interiors must not meet. Returns true when no hole is (maybe) met.
bool check_holes(Run& run, size_t i) {
  const Container2& c = run.C[run.L.placements[i].container];
  const Placed& Pi = run.P[i];
  const Polygon& A = Pi.ps.polygon;
  const Rational& r = Pi.ps.radius;
  const bool exact = Pi.ps.exact;
  bool clean = true;
  for (size_t h = 0; h < c.holes.size(); ++h) {
    if (!fk::meet(Pi.box, c.f_holes[h].box)) continue;
    const Polygon& H = c.holes[h];
    bool overlap = false, decided = true;
    std::optional<Point2> w;
    if (exact) {
      PairResult pr = exact_pair(A, Pi.f, H, c.f_holes[h]);
      overlap = pr.overlap, w = pr.witness;
    } else if (clearance2(A, H) > r * r) {
      overlap = false;
    } else {
      w = interiors_overlap(A, H);
      overlap = w && boundary_distance2(*w, A) > r * r;
      decided = overlap;
    }
    if (!decided) {
      clean = false;
      run.undecide({UndecidedCheck::in_hole, {i}, {Pi.id}, h, std::nullopt, "the item is within the rotation band of the hole", r,
                    std::nullopt});
    } else if (overlap) {
      clean = false;
      verify_inside_both(*w, A, H, "in_hole");
      std::vector<Polygon> pieces = intersection(A, H);
      const Rational a = total_area(pieces);
      ++run.rep.hole_violations;
      HoleViolation v;
      v.item = i;
      v.item_id = Pi.id;
      v.hole = h;
      v.area = exact ? Measure(a) : Measure(area_encl(a, Pi.slack, Pi.area));
      v.witness = *w;
      for (const Polygon& q : pieces) run.rep.figure.outside_regions.push_back(q);
      run.rep.figure.witnesses.push_back(*w);
      run.violate(std::move(v));
    }
  }
  return clean;
}

// 3. quality zones (rule, docs/certify2d.md §2.4): an item with min_quality q may overlap a zone
//    of quality z iff z >= q; an item without min_quality may overlap no zone.
bool check_zones(Run& run, size_t i) {
  const Layout& L = run.L;
  const Container2& c = run.C[L.placements[i].container];
  const Placed& Pi = run.P[i];
  const Polygon& A = Pi.ps.polygon;
  const Rational& r = Pi.ps.radius;
  const bool exact = Pi.ps.exact;
  bool clean = true;
  for (size_t z = 0; z < c.c->zones.size(); ++z) {
    const Zone& Z = c.c->zones[z];
    const Placement& pl = L.placements[i];
    std::optional<long> q = pl.placed ? std::nullopt : L.items[pl.item].min_quality;
    if (q && Z.quality >= *q) continue;
    if (!fk::meet(Pi.box, c.f_zones[z].box)) continue;
    std::optional<Point2> w;
    bool overlap = false, decided = true;
    if (exact) {
      PairResult pr = exact_pair(A, Pi.f, Z.shape, c.f_zones[z]);
      overlap = pr.overlap, w = pr.witness;
    } else if (clearance2(A, Z.shape) > r * r) {
      overlap = false;
    } else {
      w = interiors_overlap(A, Z.shape);
      overlap = w && boundary_distance2(*w, A) > r * r;
      decided = overlap;
    }
    if (!decided) {
      clean = false;
      run.undecide({UndecidedCheck::quality_zone, {i}, {Pi.id}, std::nullopt, z, "the item is within the rotation band of the zone", r,
                    std::nullopt});
    } else if (overlap) {
      clean = false;
      verify_inside_both(*w, A, Z.shape, "quality_zone");
      const Rational a = intersection_area(A, Z.shape);
      ++run.rep.zone_violations;
      ZoneViolation v;
      v.item = i;
      v.item_id = Pi.id;
      v.zone = z;
      v.zone_quality = Z.quality;
      v.min_quality = q;
      v.area = exact ? Measure(a) : Measure(area_encl(a, Pi.slack, Pi.area));
      v.witness = *w;
      run.rep.figure.witnesses.push_back(*w);
      run.violate(std::move(v));
    }
  }
  return clean;
}

// 4. margin: squared distance from the item to the container's boundary (outer + holes) >= m²
void check_margin(Run& run, size_t i) {
  const Container2& c = run.C[run.L.placements[i].container];
  const Placed& Pi = run.P[i];
  const Polygon& A = Pi.ps.polygon;
  const Rational& r = Pi.ps.radius;
  const bool exact = Pi.ps.exact;
  Rational d2;
  if (c.c->is_rectangle) {
    const Box2 b = bounding_box(A);
    Rational d = std::min({b.min.x - c.rect.min.x, c.rect.max.x - b.max.x, b.min.y - c.rect.min.y, c.rect.max.y - b.max.y});
    d2 = d * d;
  } else {
    d2 = boundaries_distance2(A, c.c->shape);
  }
  const Rational& m = run.opt.margin;
  if (exact || d2 < (m > r ? (m - r) * (m - r) : Rational(-1))) {
    if (d2 < m * m)
      run.violate(MarginViolation{i, Pi.id, exact ? Measure(d2) : Measure(dist2_encl(d2, r, run.opt.mpfr_bits)), m * m});
  } else if (d2 < (m + r) * (m + r)) {
    run.undecide({UndecidedCheck::margin, {i}, {Pi.id}, std::nullopt, std::nullopt,
                  "distance to the container boundary is within the rotation band of the margin", r, std::nullopt});
  }
}

void check_items(Run& run) {
  run.contained.assign(run.size(), false);
  for (size_t i = 0; i < run.size(); ++i) {
    const Inside inside = check_containment(run, i);
    const bool off_holes = check_holes(run, i);
    const bool off_zones = check_zones(run, i);
    const bool clean = inside == Inside::yes && off_holes && off_zones;
    run.contained[i] = clean;
    if (clean && run.opt.margin > 0) check_margin(run, i);
  }
}

// --- pairs: broad phase (sort by box x0, sweep) then exact narrow phase (§2.5) ------------------
std::vector<std::pair<size_t, size_t>> candidate_pairs(const Run& run) {
  const std::vector<Placed>& P = run.P;
  const size_t n = P.size();
  const double sgrow = fk::upper(run.opt.spacing);  // pairs within the spacing are candidates
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return P[a].box.x0 < P[b].box.x0 || (P[a].box.x0 == P[b].box.x0 && a < b);
  });
  std::vector<std::pair<size_t, size_t>> cand;
  for (size_t oi = 0; oi < n; ++oi) {
    limits::checkpoint();  // issue #13: per-input budget
    const size_t i = order[oi];
    const FBox gi = fk::grow(P[i].box, sgrow);
    for (size_t oj = oi + 1; oj < n && P[order[oj]].box.x0 <= gi.x1; ++oj) {
      const size_t j = order[oj];
      if (run.L.placements[i].container != run.L.placements[j].container) continue;
      if (!fk::meet(gi, P[j].box)) continue;
      cand.push_back({std::min(i, j), std::max(i, j)});
    }
  }
  std::sort(cand.begin(), cand.end());
  return cand;
}

// A contact point of two exact polygons whose interiors are disjoint but whose closures meet: some
// vertex of one lies on the other's boundary (a transversal edge crossing would make the interiors meet).
std::optional<Point2> contact_point(const Polygon& A, const Polygon& B) {
  std::optional<Point2> contact;
  for (const Polygon* pr : {&A, &B}) {
    const Polygon& other = pr == &A ? B : A;
    auto scan = [&](const Ring& ring) {
      for (const Point2& q : ring)
        if (!contact && locate(q, other) == Location::boundary) contact = q;
    };
    scan(pr->outer);
    for (const Ring& h : pr->holes) scan(h);
  }
  return contact;
}

// Overlap, touching and clearance of the candidate pair (i, j).
void check_pair(Run& run, size_t i, size_t j) {
  limits::checkpoint();  // issue #13: per-input budget
  const std::vector<Placed>& P = run.P;
  const Options& opt = run.opt;
  Report& rep = run.rep;
  const Polygon &A = P[i].ps.polygon, &B = P[j].ps.polygon;
  const bool exact = P[i].ps.exact && P[j].ps.exact;
  const Rational R = P[i].ps.radius + P[j].ps.radius;
  const std::array<size_t, 2> items{i, j};
  const std::array<std::string, 2> ids{P[i].id, P[j].id};
  bool overlap = false, meet = false, separate = false;
  std::optional<Point2> w;
  std::optional<Rational> c2;  // exact clearance² (midpoint polygons when enclosed)
  if (exact) {
    const bool boxes_touch_only = !fk::meet(P[i].box, P[j].box);  // within spacing only
    if (!boxes_touch_only) {
      PairResult pr = exact_pair(A, P[i].f, B, P[j].f);
      overlap = pr.overlap, meet = pr.meet, w = pr.witness;
    }
    separate = !meet;
  } else {
    c2 = clearance2(A, B);
    if (*c2 > R * R) {
      separate = true;
    } else {
      w = interiors_overlap(A, B);
      const Rational ri2 = P[i].ps.radius * P[i].ps.radius, rj2 = P[j].ps.radius * P[j].ps.radius;
      auto deep = [&](const Point2& p) {
        return locate(p, A) == Location::inside && locate(p, B) == Location::inside &&
               boundary_distance2(p, A) > ri2 && boundary_distance2(p, B) > rj2;
      };
      if (w && !deep(*w)) {
        // try a deeper candidate: an interior point of each piece of the midpoint intersection
        std::optional<Point2> better;
        for (const Polygon& q : intersection(A, B)) {
          Point2 cand_pt = deepest_interior_point(q);
          if (deep(cand_pt)) { better = cand_pt; break; }
        }
        w = better;
      }
      if (w) {
        overlap = meet = true;
      } else {
        run.undecide({UndecidedCheck::overlap, {i, j}, {ids[0], ids[1]}, std::nullopt, std::nullopt,
                      "the midpoint-rotation polygons are within the rotation band: overlap depends on unknown digits of cos/sin", R,
                      dist2_encl(*c2, R, opt.mpfr_bits)});
        return;
      }
    }
  }
  if (overlap) {
    verify_inside_both(*w, A, B, "overlap");
    std::vector<Polygon> pieces = intersection(A, B);
    const Rational a = total_area(pieces);
    const Encl ae = exact ? Encl{a, a} : area_encl(a, P[i].slack + P[j].slack, std::min(P[i].area, P[j].area));
    if (ae.lower > run.max_overlap) run.max_overlap = ae.lower;
    if (ae.upper > run.max_overlap_hi) run.max_overlap_hi = ae.upper;
    run.max_overlap_inexact = run.max_overlap_inexact || !exact;
    ++rep.overlapping_pairs;
    for (Polygon& q : pieces) rep.figure.overlap_regions.push_back(std::move(q));
    rep.figure.witnesses.push_back(*w);
    run.violate(OverlapViolation{items, ids, exact ? Measure(a) : Measure(ae), *w});
    return;
  }
  if (meet) {  // exact touching (only decidable for exact placements)
    ++rep.touching_pairs;
    if (opt.touching == Touching::forbidden) run.violate(TouchingViolation{items, ids, contact_point(A, B)});
  }
  if (opt.spacing > 0) {
    const Rational& s = opt.spacing;
    if (exact) {
      const Rational d2 = meet ? Rational(0) : clearance2(A, B);
      if (d2 < s * s) {
        ++rep.clearance_violations;
        run.violate(ClearanceViolation{items, ids, Measure(d2), s * s});
      }
    } else if (separate) {
      if (*c2 >= (s + R) * (s + R)) {
      } else if (s > R && *c2 < (s - R) * (s - R)) {
        ++rep.clearance_violations;
        run.violate(ClearanceViolation{items, ids, Measure(dist2_encl(*c2, R, opt.mpfr_bits)), s * s});
      } else {
        run.undecide({UndecidedCheck::clearance, {i, j}, {ids[0], ids[1]}, std::nullopt, std::nullopt,
                      "clearance is within the rotation band of the spacing", R, std::nullopt});
      }
    }
  }
}

void check_pairs(Run& run) {
  const std::vector<std::pair<size_t, size_t>> cand = candidate_pairs(run);
  run.rep.candidate_pairs = static_cast<long>(cand.size());
  for (const auto& [i, j] : cand) check_pair(run, i, j);
}

// --- metrics (§2.6) ---------------------------------------------------------------------------------
void compute_metrics(Run& run) {
  const Layout& L = run.L;
  const std::vector<Placed>& P = run.P;
  Metrics& m = run.rep.metrics;
  m.placed_count = static_cast<long>(P.size());
  m.placed_area = 0;
  for (const Placed& p : P) m.placed_area += p.area;
  m.container_area = 0;
  for (const Container2& c : run.C) m.container_area += c.area;
  m.utilization = m.container_area > 0 ? m.placed_area / m.container_area : Rational(0);
  if (L.kind == LayoutKind::strip && L.strip_width && L.strip_height) {
    StripMetrics s;
    s.length = *L.strip_width;
    s.height = *L.strip_height;
    s.density = m.placed_area / (*L.strip_width * *L.strip_height);
    bool all_exact = true;
    Rational used = 0;
    // filter (docs/filtered_kernel.md §11): an item whose upper bound of max x is below some item's
    // lower bound of max x cannot hold the maximum; only the others are measured exactly
    double floor_max = -fk::detail::kInf;
    for (const Placed& p : P)
      for (const fk::FPoint& v : p.f.v) floor_max = std::max(floor_max, fk::detail::lo(v.x, v.ex));
    for (const Placed& p : P) {
      all_exact = all_exact && p.ps.exact;
      if (p.f.box.x1 < floor_max) continue;
      auto scan = [&](const Ring& r) {
        for (const Point2& v : r)
          if (v.x > used) used = v.x;
      };
      scan(p.ps.polygon.outer);  // the max x of a polygon is on its outer ring
    }
    if (all_exact) s.used_length = used;
    m.strip = std::move(s);
  }
  bool all_placed_exact = true;
  Rational total_slack = 0;
  for (const Placed& p : P) all_placed_exact = all_placed_exact && p.ps.exact, total_slack += p.slack;
  if (run.max_overlap_inexact) m.max_overlap_area = Enclosure{run.max_overlap, run.max_overlap_hi};
  else m.max_overlap_area = run.max_overlap;
  if (run.rep.overlapping_pairs > 0 && run.opt.compute_union) {
    std::vector<Polygon> all;
    for (const Placed& p : P) all.push_back(p.ps.polygon);
    const Rational uni = union_area(all);
    if (all_placed_exact) m.union_area = Measure(uni);
    else m.union_area = Measure(area_encl(uni, total_slack, m.placed_area));
  } else if (run.rep.overlapping_pairs == 0) {
    m.union_area = Measure(m.placed_area);
  }
  m.contained_count = 0;
  for (bool b : run.contained) m.contained_count += b;
}

// --- claims (§2.7) ------------------------------------------------------------------------------
void compare_claims(Run& run) {
  const Layout& L = run.L;
  const std::vector<Placed>& P = run.P;
  const Metrics& m = run.rep.metrics;
  const size_t n = P.size();
  bool all_placed_exact = true;
  for (const Placed& p : P) all_placed_exact = all_placed_exact && p.ps.exact;
  // the exact union, when one is known (an enclosure is compared with nothing)
  std::optional<Rational> uni;
  if (run.rep.overlapping_pairs > 0 && m.union_area)
    if (const Rational* u = std::get_if<Rational>(&*m.union_area)) uni = *u;
  for (const Claim& cl : L.claims) {
    ClaimCheck j;
    j.name = cl.name;
    j.source = cl.source;
    j.text = cl.text;
    std::optional<Rational> exact;
    std::optional<long> count;
    if (cl.name == "density") exact = m.strip ? m.strip->density : m.utilization;
    else if (cl.name == "utilization") exact = m.utilization;
    else if (cl.name == "util_stock_pct") exact = m.utilization * 100;
    else if (cl.name == "covUsed_pct") {
      // claimed definition (frahan2d metric_defs): union / area of the bounding box of the placed items
      if (n > 0 && all_placed_exact) {  // midpoint boxes are not exact: not compared (issue #14)
        Box2 b = bounding_box(P[0].ps.polygon);
        for (const Placed& p : P) {
          const Box2 q = bounding_box(p.ps.polygon);
          b.min.x = std::min(b.min.x, q.min.x), b.min.y = std::min(b.min.y, q.min.y);
          b.max.x = std::max(b.max.x, q.max.x), b.max.y = std::max(b.max.y, q.max.y);
        }
        const Rational u = uni ? *uni : m.placed_area;
        exact = u / ((b.max.x - b.min.x) * (b.max.y - b.min.y)) * 100;
        j.note = "union area / area of the bounding box of all placed items";
      }
    } else if (cl.name == "max_overlap") {
      if (!run.max_overlap_inexact) exact = run.max_overlap;  // else only an enclosure: not compared
    }
    else if (cl.name == "placed") count = static_cast<long>(n);
    else if (cl.name == "overlap" || cl.name == "overlap_pairs") {
      count = run.rep.overlapping_pairs;
      j.note = "exact count of pairs with interiors meeting (the claim's own counting rule may use a tolerance)";
    } else if (cl.name == "contained") {
      count = m.contained_count;
      j.note = "numerator compared with the number of placed items inside the container and off every hole";
    }
    if (exact) {
      try {
        j.claimed_value = parse_exact(cl.text);
      } catch (const Error&) {
        continue;  // not a number (e.g. "~95 (stated)"): nothing to compare
      }
      j.exact_value = *exact;
      j.agrees = agrees_to_digits_given(*exact, cl.text, &j.digits);
    } else if (count) {
      std::string t = cl.text;
      const auto slash = t.find('/');
      if (slash != std::string::npos) t = t.substr(0, slash);
      long claimed = 0;
      try {
        claimed = std::stol(t);
      } catch (...) {
        continue;
      }
      j.claimed_count = claimed;
      j.exact_count = *count;
      j.agrees = claimed == *count;
    } else {
      continue;
    }
    run.rep.claims.push_back(std::move(j));
  }
}

// --- check states and verdict ---------------------------------------------------------------------
void decide(Run& run) {
  const Layout& L = run.L;
  const Options& opt = run.opt;
  Report& rep = run.rep;
  auto undecided = [&](UndecidedCheck c) {
    for (const Undecided& u : rep.undecided)
      if (u.check == c) return true;
    return false;
  };
  auto status = [&](long fails, UndecidedCheck c) {
    return fails > 0 ? CheckStatus::fail : undecided(c) ? CheckStatus::undecided : CheckStatus::pass;
  };
  Checks& k = rep.checks;
  k.shapes_valid = CheckStatus::pass;
  k.demand = rep.demand_violations ? CheckStatus::fail : CheckStatus::pass;
  bool raw_polygons = false;  // Frahan: placed polygons without a transform
  for (const Placement& pl : L.placements) raw_polygons = raw_polygons || pl.placed.has_value();
  k.orientation = rep.orientation_violations ? CheckStatus::fail : raw_polygons ? CheckStatus::not_checkable : CheckStatus::pass;
  k.containment = status(rep.container_violations, UndecidedCheck::containment);
  k.holes = status(rep.hole_violations, UndecidedCheck::in_hole);
  k.quality_zones = status(rep.zone_violations, UndecidedCheck::quality_zone);
  k.overlap = status(rep.overlapping_pairs, UndecidedCheck::overlap);
  k.touching = opt.touching == Touching::allowed ? CheckStatus::allowed : rep.touching_pairs ? CheckStatus::fail : CheckStatus::pass;
  k.spacing = opt.spacing > 0 ? status(rep.clearance_violations, UndecidedCheck::clearance) : CheckStatus::not_requested;
  long margin_fails = 0;
  for (const Violation& v : rep.violations) margin_fails += kind_of(v) == ViolationKind::margin;
  k.margin = opt.margin > 0 ? status(margin_fails, UndecidedCheck::margin) : CheckStatus::not_requested;
  rep.verdict = run.any_infeasible ? Verdict::infeasible : rep.undecided_checks > 0 ? Verdict::undecided : Verdict::feasible;
}

}  // namespace

Report certify(const Layout& L, const Options& opt) {
  if (opt.spacing < 0 || opt.margin < 0) throw Error(ErrorCode::invalid_argument, "--spacing and --margin must be >= 0");
  if (L.containers.empty()) throw Error(ErrorCode::invalid_argument, "layout has no container");
  Report rep;
  rep.layout_name = L.name;
  rep.format = L.format;
  rep.options = opt;
  Run run{L, opt, rep, {}, {}, {}};
  prepare_containers(run);
  place_items(run);
  check_demand(run);
  check_stock(run);
  check_orientations(run);
  check_items(run);
  check_pairs(run);
  compute_metrics(run);
  compare_claims(run);
  decide(run);
  rep.figure.placed.reserve(run.P.size());
  for (Placed& p : run.P) rep.figure.placed.push_back(std::move(p.ps.polygon));  // no copy (issue #12 goal B)
  return rep;
}

bool agrees_to_digits_given(const Rational& exact, const std::string& text, int* digits_out) {
  // decimals written = digits after '.', minus the exponent
  std::string mant = text;
  long e = 0;
  const auto epos = text.find_first_of("eE");
  if (epos != std::string::npos) {
    mant = text.substr(0, epos);
    e = std::stol(text.substr(epos + 1));
  }
  long d = 0;
  const auto dot = mant.find('.');
  if (dot != std::string::npos) d = static_cast<long>(mant.size() - dot - 1);
  d -= e;
  if (digits_out) *digits_out = static_cast<int>(d);
  const Rational claimed = parse_exact(text);
  Rational half(1, 2);
  mpz_class p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(d)));
  if (d >= 0) half /= Rational(p10);
  else half *= Rational(p10);
  return abs(exact - claimed) <= half;
}

}  // namespace packoracle::certify
