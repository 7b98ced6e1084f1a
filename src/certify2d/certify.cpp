// Exact layout certification (issue #3; docs/certify2d.md §2–§5).
// Verdicts come from exact predicates on the exact input (predicates.hpp) behind a certified
// floating-point filter (filter.hpp); Booleans (booleans.hpp) only compute the REPORTED areas of
// violations. Non-quarter-turn rotations use MPFR enclosures (rotation.cpp) and may be undecided.
#include <algorithm>
#include <cmath>
#include <map>

#include <mpfr.h>

#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/certify2d/filter.hpp"

namespace packoracle::certify {

using detail::BoundaryRelation;
using detail::FBox;
using detail::FPoly;

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::feasible: return "feasible";
    case Verdict::infeasible: return "infeasible";
    case Verdict::undecided: return "undecided";
  }
  return "?";
}

namespace {

// Sorted distinct vertex y-coordinates over all rings.
std::vector<Rational> vertex_ys(const Polygon& p) {
  std::vector<Rational> ys;
  for (const Point2& v : p.outer) ys.push_back(v.y);
  for (const Ring& h : p.holes)
    for (const Point2& v : h) ys.push_back(v.y);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  return ys;
}

// Sorted x of the crossings of the line y = y0 with every edge (all rings); y0 is no vertex y, so
// every crossing is transversal and, the rings being simple and disjoint, the x's are distinct.
std::vector<Rational> crossings(const Polygon& p, const Rational& y0) {
  std::vector<Rational> xs;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2 &a = r[i], &b = r[(i + 1) % r.size()];
      if ((a.y < y0) != (b.y < y0)) xs.push_back(a.x + (b.x - a.x) * (y0 - a.y) / (b.y - a.y));
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  std::sort(xs.begin(), xs.end());
  return xs;
}

// The candidate interior points: on the middle line of each slab between consecutive vertex
// y's, the midpoint of each interval (x_{2m}, x_{2m+1}) — strictly inside by the even-odd rule.
// Exact, no iteration cap (issue #14 item 7). `first_only`: the first candidate only.
std::vector<Point2> interior_candidates(const Polygon& p, bool first_only) {
  const std::vector<Rational> ys = vertex_ys(p);
  std::vector<Point2> out;
  for (size_t k = 0; k + 1 < ys.size(); ++k) {
    const Rational y0 = (ys[k] + ys[k + 1]) / 2;
    const std::vector<Rational> xs = crossings(p, y0);
    if (xs.size() % 2 != 0) throw Error(ErrorCode::internal, "interior_point_of: odd number of crossings");
    for (size_t m = 0; m + 1 < xs.size(); m += 2) {
      out.push_back({(xs[m] + xs[m + 1]) / 2, y0});
      if (first_only) return out;
    }
  }
  return out;
}

}  // namespace

Point2 interior_point_of(const Polygon& p) {
  const std::vector<Point2> c = interior_candidates(p, true);
  if (c.empty()) throw Error(ErrorCode::internal, "interior_point_of: polygon without area");
  return c[0];
}

namespace {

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
  for (const Point2& c : interior_candidates(p, false)) {
    const Rational d2 = boundary_distance2(c, p);
    if (d2 > best_d2) best_d2 = d2, best = c;
  }
  if (!best) throw Error(ErrorCode::internal, "interior_point_of: polygon without area");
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

OrderedJson point_json(const Point2& p) { return to_json(p); }
OrderedJson point_double(const Point2& p) { return OrderedJson::array({to_double(p.x), to_double(p.y)}); }

// --- enclosures of figures measured on midpoint polygons (issue #14 item 1; §3) -----------------
// The true item A' is the image of the midpoint polygon A under a map moving no point more than
// r, so A Δ A' lies within distance r of ∂A; its area is at most Σ over the edges of the stadium
// area 2r·len + πr² ≤ 2r(|dx| + |dy|) + 4r². Areas of A' ∩ X, A' \ X, unions then lie within that
// slack of the midpoint figure; distances within r (Hausdorff distance of A and A' is ≤ r).
struct Encl {
  Rational lo, hi;
};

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
  if (e.lo < 0) e.lo = 0;
  if (e.hi > cap) e.hi = cap;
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

OrderedJson encl_json(const Encl& e) {
  OrderedJson j = OrderedJson::object();
  j["lower"] = to_json(e.lo);
  j["upper"] = to_json(e.hi);
  j["lower_double"] = to_double(e.lo);
  j["upper_double"] = to_double(e.hi);
  return j;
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
    if (locate(A.outer[0], B) != Location::inside && locate(B.outer[0], A) != Location::inside) return r;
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

FBox grow(const FBox& b, double g) { return {b.x0 - g, b.y0 - g, b.x1 + g, b.y1 + g}; }
double up(const Rational& r) { return std::nextafter(std::nextafter(r.get_d(), INFINITY), INFINITY) * (1 + 1e-12) + 1e-300; }

struct Container2 {
  const Container* c;
  Polygon outer;  // outer ring only
  FPoly f_outer;
  std::vector<Polygon> holes;  // CCW
  std::vector<FPoly> f_holes;
  std::vector<FPoly> f_zones;
  Box2 rect;  // when is_rectangle
  Rational area;
};

OrderedJson ids_json(const std::vector<Placed>& P, size_t i, size_t j) {
  return OrderedJson::array({P[i].id, P[j].id});
}

}  // namespace

Report certify(const Layout& L, const Options& opt) {
  Report rep;
  OrderedJson violations = OrderedJson::array(), undecided = OrderedJson::array();
  OrderedJson rotations = OrderedJson::array();
  bool any_infeasible = false;
  auto violate = [&](OrderedJson v) {
    any_infeasible = true;
    violations.push_back(std::move(v));
  };
  auto undecide = [&](OrderedJson v) {
    ++rep.undecided_checks;
    undecided.push_back(std::move(v));
  };
  if (opt.spacing < 0 || opt.margin < 0) throw Error(ErrorCode::invalid_argument, "--spacing and --margin must be >= 0");
  if (L.containers.empty()) throw Error(ErrorCode::invalid_argument, "layout has no container");

  // --- containers -----------------------------------------------------------------------------
  std::vector<Container2> C(L.containers.size());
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
    C[k].area = area(c.shape);
  }

  // --- placed items -----------------------------------------------------------------------------
  const size_t n = L.placements.size();
  std::vector<Placed> P(n);
  for (size_t i = 0; i < n; ++i) {
    const Placement& pl = L.placements[i];
    if (pl.container >= C.size()) throw Error(ErrorCode::invalid_argument, "placement names an unknown container", static_cast<long>(i));
    if (pl.placed) {
      P[i].ps.polygon = *pl.placed;
      P[i].area = area(*pl.placed);
      P[i].id = std::to_string(i);
    } else {
      if (pl.item >= L.items.size()) throw Error(ErrorCode::invalid_argument, "placement names an unknown item", static_cast<long>(i));
      const ItemType& it = L.items[pl.item];
      P[i].ps = place(it.shape, pl.rotation_deg, pl.translation, opt.mpfr_bits);
      P[i].area = area(it.shape);  // rotation-invariant, exact even for enclosed rotations
      P[i].id = it.id;
      if (!P[i].ps.exact) {
        OrderedJson r = OrderedJson::object();
        r["item"] = static_cast<long>(i);
        r["item_id"] = it.id;
        r["rotation"] = to_json(pl.rotation_deg);
        r["exact"] = false;
        r["reason"] = "cos/sin of a non-multiple of 90 degrees are irrational: MPFR enclosure";
        r["enclosure_width"] = to_double(P[i].ps.enclosure_width);
        r["displacement_bound"] = to_double(P[i].ps.radius);
        rotations.push_back(std::move(r));
      }
    }
    if (!P[i].ps.exact) P[i].slack = boundary_band_area(P[i].ps.polygon, P[i].ps.radius);
    P[i].f = detail::make_fpoly(P[i].ps.polygon);
    P[i].box = grow(P[i].f.box, P[i].ps.exact ? 0.0 : up(P[i].ps.radius));
    rep.figure.placed.push_back(P[i].ps.polygon);
    rep.figure.placed_container.push_back(pl.container);
  }
  for (const Container2& c : C) rep.figure.containers.push_back(c.c->shape);

  // --- demand, stock, orientation ----------------------------------------------------------------
  if (L.demand_rule == DemandRule::exact) {
    std::vector<long> count(L.items.size(), 0);
    for (const Placement& pl : L.placements)
      if (pl.item < L.items.size()) ++count[pl.item];
    for (size_t t = 0; t < L.items.size(); ++t)
      if (count[t] != L.items[t].demand) {
        ++rep.demand_violations;
        OrderedJson v = OrderedJson::object();
        v["kind"] = "demand";
        v["item_id"] = L.items[t].id;
        v["demand"] = L.items[t].demand;
        v["placed"] = count[t];
        v["problem"] = count[t] < L.items[t].demand ? "missing" : "extra";
        violate(std::move(v));
      }
  } else if (L.max_total_items && static_cast<long>(n) > *L.max_total_items) {
    ++rep.demand_violations;
    OrderedJson v = OrderedJson::object();
    v["kind"] = "demand";
    v["rule"] = "at_most";
    v["available"] = *L.max_total_items;
    v["placed"] = static_cast<long>(n);
    v["problem"] = "extra";
    violate(std::move(v));
  }
  if (L.kind == LayoutKind::bins) {
    // a bin counts once per layout; Layout::containers holds one entry per used bin copy
    std::map<std::string, long> per_id;
    for (const Container& c : L.containers) ++per_id[c.id];
    for (const Container& c : L.containers)
      if (c.stock >= 0 && per_id[c.id] > c.stock) {
        OrderedJson v = OrderedJson::object();
        v["kind"] = "stock";
        v["bin_id"] = c.id;
        v["stock"] = c.stock;
        v["used"] = per_id[c.id];
        per_id[c.id] = -1;  // report once
        violate(std::move(v));
      }
  }
  for (size_t i = 0; i < n; ++i) {
    const Placement& pl = L.placements[i];
    if (pl.placed || !L.items[pl.item].orientations) continue;
    const Rational r = reduce_degrees(pl.rotation_deg);
    bool ok = false;
    for (const Rational& a : *L.items[pl.item].orientations) ok = ok || a == r;
    if (!ok) {
      ++rep.orientation_violations;
      OrderedJson v = OrderedJson::object();
      v["kind"] = "orientation";
      v["item"] = static_cast<long>(i);
      v["item_id"] = P[i].id;
      v["rotation"] = to_json(pl.rotation_deg);
      v["rotation_mod_360"] = to_json(r);
      OrderedJson al = OrderedJson::array();
      for (const Rational& a : *L.items[pl.item].orientations) al.push_back(to_json(a));
      v["allowed"] = std::move(al);
      violate(std::move(v));
    }
  }

  // --- containment, holes, quality zones, margin (§2.3) ----------------------------------------
  std::vector<bool> contained(n, false);
  for (size_t i = 0; i < n; ++i) {
    const Container2& c = C[L.placements[i].container];
    const Polygon& A = P[i].ps.polygon;
    const Rational& r = P[i].ps.radius;
    const bool exact = P[i].ps.exact;
    // 1. inside the outer ring?
    enum { yes, no, unsure } inside = unsure;
    if (c.c->is_rectangle) {
      const Box2 b = bounding_box(A);
      if (b.min.x - r >= c.rect.min.x && b.max.x + r <= c.rect.max.x && b.min.y - r >= c.rect.min.y &&
          b.max.y + r <= c.rect.max.y)
        inside = yes;
      else if (exact)
        inside = no;
    } else if (exact) {
      const BoundaryRelation rel = detail::boundary_relation(P[i].f, c.f_outer);
      if (rel == BoundaryRelation::disjoint)
        inside = locate(A.outer[0], c.outer) == Location::inside ? yes : no;
      else if (rel == BoundaryRelation::crossing)
        inside = no;
      else
        inside = contains(c.outer, A) ? yes : no;
    } else {
      if (contains(c.outer, A) && boundaries_distance2(A, c.outer) > r * r) inside = yes;
    }
    if (inside != yes) {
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
      if (best) w = exact ? interior_point_of(*best) : deepest_interior_point(*best);
      bool decided = inside == no;
      if (!exact && w && locate(*w, c.outer) == Location::outside && boundary_distance2(*w, A) > r * r)
        decided = true;  // the witness stays interior to the item for every rotation in the enclosure
      if (decided) {
        if (!w) throw Error(ErrorCode::internal, "certify: outside item without an outside piece");
        if (locate(*w, A) != Location::inside || locate(*w, c.outer) != Location::outside)
          throw Error(ErrorCode::internal, "certify: outside witness failed verification");
        ++rep.container_violations;
        OrderedJson v = OrderedJson::object();
        v["kind"] = "outside_container";
        v["item"] = static_cast<long>(i);
        v["item_id"] = P[i].id;
        if (L.kind == LayoutKind::bins) v["bin"] = static_cast<long>(L.placements[i].container);
        if (exact) {
          v["area_outside"] = to_json(out_area);
          v["area_outside_double"] = to_double(out_area);
        } else {
          v["area_outside_enclosure"] = encl_json(area_encl(out_area, P[i].slack, P[i].area));
        }
        v["witness"] = point_json(*w);
        v["witness_double"] = point_double(*w);
        for (const Polygon& q : pieces) rep.figure.outside_regions.push_back(q);
        rep.figure.witnesses.push_back(*w);
        violate(std::move(v));
      } else {
        OrderedJson v = OrderedJson::object();
        v["check"] = "containment";
        v["item"] = static_cast<long>(i);
        v["item_id"] = P[i].id;
        v["reason"] = "the item's boundary is within the rotation band of the container boundary";
        v["band"] = to_double(r);
        undecide(std::move(v));
      }
    }
    // 2. sheet holes (defects): interiors must not meet
    bool clean = inside == yes;
    for (size_t h = 0; h < c.holes.size(); ++h) {
      if (!detail::boxes_meet(P[i].box, c.f_holes[h].box)) continue;
      const Polygon& H = c.holes[h];
      bool overlap = false, decided = true;
      std::optional<Point2> w;
      if (exact) {
        PairResult pr = exact_pair(A, P[i].f, H, c.f_holes[h]);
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
        OrderedJson v = OrderedJson::object();
        v["check"] = "in_hole";
        v["item"] = static_cast<long>(i);
        v["item_id"] = P[i].id;
        v["hole"] = static_cast<long>(h);
        v["reason"] = "the item is within the rotation band of the hole";
        v["band"] = to_double(r);
        undecide(std::move(v));
      } else if (overlap) {
        clean = false;
        verify_inside_both(*w, A, H, "in_hole");
        std::vector<Polygon> pieces = intersection(A, H);
        const Rational a = total_area(pieces);
        ++rep.hole_violations;
        OrderedJson v = OrderedJson::object();
        v["kind"] = "in_hole";
        v["item"] = static_cast<long>(i);
        v["item_id"] = P[i].id;
        v["hole"] = static_cast<long>(h);
        if (exact) {
          v["area"] = to_json(a);
          v["area_double"] = to_double(a);
        } else {
          v["area_enclosure"] = encl_json(area_encl(a, P[i].slack, P[i].area));
        }
        v["witness"] = point_json(*w);
        v["witness_double"] = point_double(*w);
        for (const Polygon& q : pieces) rep.figure.outside_regions.push_back(q);
        rep.figure.witnesses.push_back(*w);
        violate(std::move(v));
      }
    }
    // 3. quality zones (rule, docs/certify2d.md §2.4): an item with min_quality q may overlap a zone
    //    of quality z iff z >= q; an item without min_quality may overlap no zone.
    for (size_t z = 0; z < c.c->zones.size(); ++z) {
      const Zone& Z = c.c->zones[z];
      const Placement& pl = L.placements[i];
      std::optional<long> q = pl.placed ? std::nullopt : L.items[pl.item].min_quality;
      if (q && Z.quality >= *q) continue;
      if (!detail::boxes_meet(P[i].box, c.f_zones[z].box)) continue;
      std::optional<Point2> w;
      bool overlap = false, decided = true;
      if (exact) {
        PairResult pr = exact_pair(A, P[i].f, Z.shape, c.f_zones[z]);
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
        OrderedJson v = OrderedJson::object();
        v["check"] = "quality_zone";
        v["item"] = static_cast<long>(i);
        v["zone"] = static_cast<long>(z);
        v["reason"] = "the item is within the rotation band of the zone";
        v["band"] = to_double(r);
        undecide(std::move(v));
      } else if (overlap) {
        clean = false;
        verify_inside_both(*w, A, Z.shape, "quality_zone");
        const Rational a = intersection_area(A, Z.shape);
        ++rep.zone_violations;
        OrderedJson v = OrderedJson::object();
        v["kind"] = "quality_zone";
        v["item"] = static_cast<long>(i);
        v["item_id"] = P[i].id;
        v["zone"] = static_cast<long>(z);
        v["zone_quality"] = Z.quality;
        v["min_quality"] = q ? OrderedJson(*q) : OrderedJson(nullptr);
        if (exact) {
          v["area"] = to_json(a);
          v["area_double"] = to_double(a);
        } else {
          v["area_enclosure"] = encl_json(area_encl(a, P[i].slack, P[i].area));
        }
        v["witness"] = point_json(*w);
        v["witness_double"] = point_double(*w);
        rep.figure.witnesses.push_back(*w);
        violate(std::move(v));
      }
    }
    contained[i] = clean;
    // 4. margin: squared distance from the item to the container's boundary (outer + holes) >= m²
    if (clean && opt.margin > 0) {
      Rational d2;
      if (c.c->is_rectangle) {
        const Box2 b = bounding_box(A);
        Rational d = std::min({b.min.x - c.rect.min.x, c.rect.max.x - b.max.x, b.min.y - c.rect.min.y, c.rect.max.y - b.max.y});
        d2 = d * d;
      } else {
        d2 = boundaries_distance2(A, c.c->shape);
      }
      const Rational& m = opt.margin;
      if (exact || d2 < (m > r ? (m - r) * (m - r) : Rational(-1))) {
        if (d2 < m * m) {
          OrderedJson v = OrderedJson::object();
          v["kind"] = "margin";
          v["item"] = static_cast<long>(i);
          v["item_id"] = P[i].id;
          if (exact) {
            v["distance2"] = to_json(d2);
            v["distance2_double"] = to_double(d2);
          } else {
            v["distance2_enclosure"] = encl_json(dist2_encl(d2, r, opt.mpfr_bits));
          }
          v["margin2"] = to_json(m * m);
          violate(std::move(v));
        }
      } else if (d2 < (m + r) * (m + r)) {
        OrderedJson v = OrderedJson::object();
        v["check"] = "margin";
        v["item"] = static_cast<long>(i);
        v["reason"] = "distance to the container boundary is within the rotation band of the margin";
        v["band"] = to_double(r);
        undecide(std::move(v));
      }
    }
  }

  // --- pairs: broad phase (sort by box x0, sweep) then exact narrow phase (§2.5) ---------------
  const double sgrow = opt.spacing > 0 ? up(opt.spacing) : 0.0;
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return P[a].box.x0 < P[b].box.x0 || (P[a].box.x0 == P[b].box.x0 && a < b);
  });
  std::vector<std::pair<size_t, size_t>> cand;
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    for (size_t oj = oi + 1; oj < n && P[order[oj]].box.x0 <= P[i].box.x1 + sgrow; ++oj) {
      const size_t j = order[oj];
      if (L.placements[i].container != L.placements[j].container) continue;
      if (!detail::boxes_meet(P[i].box, P[j].box, sgrow)) continue;
      cand.push_back({std::min(i, j), std::max(i, j)});
    }
  }
  std::sort(cand.begin(), cand.end());
  Rational max_overlap = 0, max_overlap_hi = 0;  // enclosure over the decided overlapping pairs
  bool max_overlap_inexact = false;
  std::vector<Polygon> overlap_pieces;
  for (const auto& [i, j] : cand) {
    const Polygon &A = P[i].ps.polygon, &B = P[j].ps.polygon;
    const bool exact = P[i].ps.exact && P[j].ps.exact;
    const Rational R = P[i].ps.radius + P[j].ps.radius;
    bool overlap = false, meet = false, separate = false;
    std::optional<Point2> w;
    std::optional<Rational> c2;  // exact clearance² (midpoint polygons when enclosed)
    if (exact) {
      const bool boxes_touch_only = !detail::boxes_meet(P[i].box, P[j].box);  // within spacing only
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
          OrderedJson v = OrderedJson::object();
          v["check"] = "overlap";
          v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
          v["item_ids"] = ids_json(P, i, j);
          v["reason"] = "the midpoint-rotation polygons are within the rotation band: overlap depends on unknown digits of cos/sin";
          v["band"] = to_double(R);
          v["clearance2_enclosure"] = encl_json(dist2_encl(*c2, R, opt.mpfr_bits));
          undecide(std::move(v));
          continue;
        }
      }
    }
    if (overlap) {
      verify_inside_both(*w, A, B, "overlap");
      std::vector<Polygon> pieces = intersection(A, B);
      const Rational a = total_area(pieces);
      const Encl ae = exact ? Encl{a, a} : area_encl(a, P[i].slack + P[j].slack, std::min(P[i].area, P[j].area));
      if (ae.lo > max_overlap) max_overlap = ae.lo;
      if (ae.hi > max_overlap_hi) max_overlap_hi = ae.hi;
      max_overlap_inexact = max_overlap_inexact || !exact;
      ++rep.overlapping_pairs;
      OrderedJson v = OrderedJson::object();
      v["kind"] = "overlap";
      v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
      v["item_ids"] = ids_json(P, i, j);
      if (exact) {
        v["area"] = to_json(a);
        v["area_double"] = to_double(a);
      } else {
        v["area_enclosure"] = encl_json(ae);
      }
      v["witness"] = point_json(*w);
      v["witness_double"] = point_double(*w);
      for (Polygon& q : pieces) rep.figure.overlap_regions.push_back(std::move(q));
      rep.figure.witnesses.push_back(*w);
      violate(std::move(v));
      continue;
    }
    if (meet) {  // exact touching (only decidable for exact placements)
      ++rep.touching_pairs;
      if (opt.touching == Touching::forbidden) {
        OrderedJson v = OrderedJson::object();
        v["kind"] = "touching";
        v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
        v["item_ids"] = ids_json(P, i, j);
        // a contact point: when interiors are disjoint but the closed sets meet, some vertex of one
        // lies on the other's boundary (a transversal edge crossing would make the interiors meet)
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
        if (contact) v["contact"] = point_json(*contact);
        violate(std::move(v));
      }
    }
    if (opt.spacing > 0) {
      const Rational& s = opt.spacing;
      if (exact) {
        const Rational d2 = meet ? Rational(0) : clearance2(A, B);
        if (d2 < s * s) {
          ++rep.clearance_violations;
          OrderedJson v = OrderedJson::object();
          v["kind"] = "clearance";
          v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
          v["item_ids"] = ids_json(P, i, j);
          v["distance2"] = to_json(d2);
          v["distance2_double"] = to_double(d2);
          v["spacing2"] = to_json(s * s);
          violate(std::move(v));
        }
      } else if (separate) {
        if (*c2 >= (s + R) * (s + R)) {
        } else if (s > R && *c2 < (s - R) * (s - R)) {
          ++rep.clearance_violations;
          OrderedJson v = OrderedJson::object();
          v["kind"] = "clearance";
          v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
          v["item_ids"] = ids_json(P, i, j);
          v["distance2_enclosure"] = encl_json(dist2_encl(*c2, R, opt.mpfr_bits));
          v["spacing2"] = to_json(s * s);
          violate(std::move(v));
        } else {
          OrderedJson v = OrderedJson::object();
          v["check"] = "clearance";
          v["items"] = OrderedJson::array({static_cast<long>(i), static_cast<long>(j)});
          v["item_ids"] = ids_json(P, i, j);
          v["reason"] = "clearance is within the rotation band of the spacing";
          v["band"] = to_double(R);
          undecide(std::move(v));
        }
      }
    }
  }

  // --- metrics (§2.6) ------------------------------------------------------------------------------
  Rational placed_area = 0;
  for (const Placed& p : P) placed_area += p.area;
  Rational container_area = 0;
  for (const Container2& c : C) container_area += c.area;
  OrderedJson metrics = OrderedJson::object();
  metrics["placed_count"] = static_cast<long>(n);
  metrics["placed_area"] = to_json(placed_area);
  metrics["placed_area_double"] = to_double(placed_area);
  metrics["container_area"] = to_json(container_area);
  const Rational util = container_area > 0 ? placed_area / container_area : Rational(0);
  metrics["utilization"] = to_json(util);
  metrics["utilization_double"] = to_double(util);
  std::optional<Rational> density;
  if (L.kind == LayoutKind::strip && L.strip_width && L.strip_height) {
    metrics["strip_length"] = to_json(*L.strip_width);
    metrics["strip_height"] = to_json(*L.strip_height);
    density = placed_area / (*L.strip_width * *L.strip_height);
    metrics["density"] = to_json(*density);
    metrics["density_double"] = to_double(*density);
    bool all_exact = true;
    Rational used = 0;
    for (const Placed& p : P) {
      all_exact = all_exact && p.ps.exact;
      const Box2 b = bounding_box(p.ps.polygon);
      if (b.max.x > used) used = b.max.x;
    }
    metrics["used_length"] = all_exact ? to_json(used) : OrderedJson(nullptr);
  } else {
    metrics["strip_length"] = nullptr;
    metrics["density"] = nullptr;
  }
  bool all_placed_exact = true;
  Rational total_slack = 0;
  for (const Placed& p : P) all_placed_exact = all_placed_exact && p.ps.exact, total_slack += p.slack;
  if (max_overlap_inexact) {
    metrics["max_overlap_area"] = nullptr;
    metrics["max_overlap_area_enclosure"] = encl_json({max_overlap, max_overlap_hi});
  } else {
    metrics["max_overlap_area"] = to_json(max_overlap);
  }
  std::optional<Rational> uni;
  if (rep.overlapping_pairs > 0 && opt.compute_union) {
    std::vector<Polygon> all;
    for (const Placed& p : P) all.push_back(p.ps.polygon);
    uni = union_area(all);
    if (all_placed_exact) {
      metrics["union_area"] = to_json(*uni);
    } else {
      metrics["union_area"] = nullptr;
      metrics["union_area_enclosure"] = encl_json(area_encl(*uni, total_slack, placed_area));
      uni.reset();  // not exact: no claim is compared with it
    }
  } else {
    metrics["union_area"] = rep.overlapping_pairs == 0 ? to_json(placed_area) : OrderedJson(nullptr);
  }
  long contained_count = 0;
  for (bool b : contained) contained_count += b;
  metrics["contained_count"] = contained_count;

  // --- claims (§2.7) ------------------------------------------------------------------------------
  OrderedJson claims = OrderedJson::array();
  for (const Claim& cl : L.claims) {
    OrderedJson j = OrderedJson::object();
    j["name"] = cl.name;
    j["source"] = cl.source;
    std::optional<Rational> exact;
    std::optional<long> count;
    std::string note;
    if (cl.name == "density") exact = density ? *density : util;
    else if (cl.name == "utilization") exact = util;
    else if (cl.name == "util_stock_pct") exact = util * 100;
    else if (cl.name == "covUsed_pct") {
      // claimed definition (frahan2d metric_defs): union / area of the bounding box of the placed items
      if (n > 0 && all_placed_exact) {  // midpoint boxes are not exact: not compared (issue #14)
        Box2 b = bounding_box(P[0].ps.polygon);
        for (const Placed& p : P) {
          const Box2 q = bounding_box(p.ps.polygon);
          b.min.x = std::min(b.min.x, q.min.x), b.min.y = std::min(b.min.y, q.min.y);
          b.max.x = std::max(b.max.x, q.max.x), b.max.y = std::max(b.max.y, q.max.y);
        }
        const Rational u = uni ? *uni : placed_area;
        exact = u / ((b.max.x - b.min.x) * (b.max.y - b.min.y)) * 100;
        note = "union area / area of the bounding box of all placed items";
      }
    } else if (cl.name == "max_overlap") {
      if (!max_overlap_inexact) exact = max_overlap;  // else only an enclosure: not compared
    }
    else if (cl.name == "placed") count = static_cast<long>(n);
    else if (cl.name == "overlap" || cl.name == "overlap_pairs") {
      count = rep.overlapping_pairs;
      note = "exact count of pairs with interiors meeting (the claim's own counting rule may use a tolerance)";
    } else if (cl.name == "contained") {
      count = contained_count;
      note = "numerator compared with the number of placed items inside the container and off every hole";
    }
    if (exact) {
      try {
        parse_exact(cl.text);
      } catch (const Error&) {
        continue;  // not a number (e.g. "~95 (stated)"): nothing to compare
      }
      int digits = 0;
      j["claimed"] = to_double(parse_exact(cl.text));
      j["claimed_text"] = cl.text;
      j["exact"] = to_json(*exact);
      j["exact_double"] = to_double(*exact);
      j["agrees_to_digits_given"] = agrees_to_digits_given(*exact, cl.text, &digits);
      j["digits"] = digits;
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
      if (slash == std::string::npos) j["claimed"] = claimed;
      else j["claimed"] = cl.text;
      j["exact"] = *count;
      j["agrees_to_digits_given"] = claimed == *count;
    } else {
      continue;
    }
    if (!note.empty()) j["note"] = note;
    claims.push_back(std::move(j));
  }

  // --- document -------------------------------------------------------------------------------
  rep.verdict = any_infeasible ? Verdict::infeasible : rep.undecided_checks > 0 ? Verdict::undecided : Verdict::feasible;
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = to_string(rep.verdict);
  if (!L.name.empty()) doc["layout"] = L.name;
  doc["format"] = L.format;
  OrderedJson o = OrderedJson::object();
  o["numbers"] = packoracle::to_string(opt.numbers);
  o["touching"] = opt.touching == Touching::allowed ? "allowed" : "forbidden";
  o["spacing"] = to_json(opt.spacing);
  o["margin"] = to_json(opt.margin);
  o["mpfr_bits"] = opt.mpfr_bits;
  o["quality_zone_rule"] = "min_quality q may overlap zones of quality >= q; no min_quality: no zone; holes: none";
  doc["options"] = std::move(o);
  OrderedJson checks = OrderedJson::object();
  auto status = [&](long fails, const char* undecided_check) {
    if (fails > 0) return "fail";
    for (const auto& u : undecided)
      if (u["check"] == undecided_check) return "undecided";
    return "pass";
  };
  checks["shapes_valid"] = "pass";
  checks["demand"] = rep.demand_violations ? "fail" : "pass";
  bool raw_polygons = false;  // Frahan: placed polygons without a transform
  for (const Placement& pl : L.placements) raw_polygons = raw_polygons || pl.placed.has_value();
  checks["orientation"] = rep.orientation_violations ? "fail" : raw_polygons ? "not_checkable" : "pass";
  checks["containment"] = status(rep.container_violations, "containment");
  checks["holes"] = status(rep.hole_violations, "in_hole");
  checks["quality_zones"] = status(rep.zone_violations, "quality_zone");
  checks["overlap"] = status(rep.overlapping_pairs, "overlap");
  checks["touching"] = opt.touching == Touching::allowed ? "allowed" : (rep.touching_pairs ? "fail" : "pass");
  checks["spacing"] = opt.spacing > 0 ? status(rep.clearance_violations, "clearance") : "not_requested";
  long margin_fails = 0;
  for (const auto& v : violations) margin_fails += v["kind"] == "margin";
  checks["margin"] = opt.margin > 0 ? status(margin_fails, "margin") : "not_requested";
  doc["checks"] = std::move(checks);
  doc["violations"] = std::move(violations);
  doc["undecided"] = std::move(undecided);
  doc["inexact_rotations"] = std::move(rotations);
  doc["touching_pairs"] = rep.touching_pairs;
  OrderedJson counts = OrderedJson::object();
  counts["overlapping_pairs"] = rep.overlapping_pairs;
  counts["container_violations"] = rep.container_violations;
  counts["hole_violations"] = rep.hole_violations;
  counts["zone_violations"] = rep.zone_violations;
  counts["clearance_violations"] = rep.clearance_violations;
  counts["demand_violations"] = rep.demand_violations;
  counts["orientation_violations"] = rep.orientation_violations;
  counts["undecided_checks"] = rep.undecided_checks;
  counts["candidate_pairs"] = static_cast<long>(cand.size());
  doc["counts"] = std::move(counts);
  doc["metrics"] = std::move(metrics);
  doc["claims"] = std::move(claims);
  rep.doc = std::move(doc);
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
