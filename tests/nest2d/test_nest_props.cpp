// Properties of the exact nester (issue #8 tests; docs/nest.md §7). Oracles independent of the
// nester's code path: (1) the written layout document, parsed back by certify's reader, certifies
// feasible; (2) every placed part's p* and rotation equal the brute-force answer over
// feasible_set_reference (arrangement of all contact segments, direct overlap predicates: no NFP,
// IFP, cache, clipping or pruning) given the parts placed before it, with the lexicographic
// minimum and the rotation tie rule recomputed here; every unplaced part has an empty reference F
// in every rotation. Seed: RC_PARAMS from CTest.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/nest_json.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

#include <algorithm>

using namespace packoracle;
using namespace packoracle::test;
using certify::Layout;
using certify::LayoutKind;

namespace {

// An exact frame x → s·x + o applied to every generated coordinate (hard cases: thirds, tiny
// dyadic scales, a large offset, the binary64 value of 0.1).
struct Frame {
  Rational s = 1, ox = 0, oy = 0;
  Point2 operator()(long x, long y) const { return {s * x + ox, s * y + oy}; }
};

Polygon gen_piece(const Frame& f, int w, int h) {
  const int kind = *rc::gen::inRange(0, 4);
  if (kind == 0 || w < 2 || h < 2) return make_polygon({f(0, 0), f(w, 0), f(w, h), f(0, h)}, {});
  if (kind == 1) {  // L
    const int cw = *rc::gen::inRange(1, w), ch = *rc::gen::inRange(1, h);
    return make_polygon({f(0, 0), f(w, 0), f(w, h - ch), f(w - cw, h - ch), f(w - cw, h), f(0, h)}, {});
  }
  if (kind == 2) return make_polygon({f(0, 0), f(w, 0), f(0, h)}, {});  // right triangle (slanted edge)
  // a frame with an exact hole (part-in-part hosts)
  if (w >= 3 && h >= 3) return make_polygon({f(0, 0), f(w, 0), f(w, h), f(0, h)}, {{f(1, 1), f(1, h - 1), f(w - 1, h - 1), f(w - 1, 1)}});
  return make_polygon({f(0, 0), f(w, 0), f(w, h), f(0, h)}, {});
}

Frame gen_frame() {
  Frame f;
  switch (*rc::gen::inRange(0, 5)) {
    case 0: break;
    case 1: f.s = ratio(1, 3); break;
    case 2: f.s = ratio(3, 1024); break;
    case 3: f.s = apply_number_model(ratio(1, 10), NumberModel::binary64); break;
    default: f.ox = Rational(1000000000) + ratio(1, 3), f.oy = ratio(-7, 2); break;
  }
  return f;
}

Point2 lexmin(const Region& r, nest::Rule rule, bool& found) {
  found = false;
  Point2 best;
  auto less = [&](const Point2& a, const Point2& b) {
    return rule == nest::Rule::xy ? (a.x < b.x || (a.x == b.x && a.y < b.y)) : (a.y < b.y || (a.y == b.y && a.x < b.x));
  };
  auto see = [&](const Point2& p) {
    if (!found || less(p, best)) best = p, found = true;
  };
  for (const Polygon& f : r.faces) {
    for (const Point2& v : f.outer) see(v);
    for (const Ring& h : f.holes)
      for (const Point2& v : h) see(v);
  }
  for (const Segment2& e : r.edges) see(e.a), see(e.b);
  for (const Point2& p : r.points) see(p);
  return best;
}

}  // namespace

TEST_CASE("nest properties: certified output, p* equals the brute-force minimum", "[property][nest]") {
  rc::prop("nest", [] {
    const Frame f = gen_frame();
    const bool strip = *rc::gen::inRange(0, 3) == 0;
    const int W = *rc::gen::inRange(3, 8), H = *rc::gen::inRange(2, 6);
    Layout L;
    L.name = "prop";
    L.format = "packoracle";
    L.kind = strip ? LayoutKind::strip : LayoutKind::sheet;
    certify::Container c;
    c.id = "sheet";
    std::vector<Ring> holes;
    if (!strip && W >= 5 && H >= 4 && *rc::gen::inRange(0, 3) == 0) holes.push_back({f(2, 1), f(2, 2), f(3, 2), f(3, 1)});
    c.shape = make_polygon({f(0, 0), f(W, 0), f(W, H), f(0, H)}, holes);
    if (strip) {
      L.strip_height = f.s * H;
      c.shape = make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {});
    }
    L.containers.push_back(c);
    const int ntypes = *rc::gen::inRange(1, 4);
    long copies = 0;
    for (int t = 0; t < ntypes; ++t) {
      certify::ItemType it;
      it.id = std::to_string(t);
      const Frame pf{f.s, f.ox * (t % 2), f.oy * (t % 2)};  // item frames: at the origin or far away
      it.shape = gen_piece(pf, *rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4));
      it.demand = *rc::gen::inRange(1, 3);
      copies += it.demand;
      std::vector<Rational> rots;
      const int first = *rc::gen::inRange(0, 4), n = *rc::gen::inRange(1, 3);
      for (int k = 0; k < n; ++k) rots.push_back(90 * ((first + k * (1 + *rc::gen::inRange(0, 2))) % 4));
      it.orientations = rots;
      L.items.push_back(it);
    }
    RC_PRE(copies <= 5);
    nest::Options opt;
    if (*rc::gen::inRange(0, 4) == 0) opt.rule = strip ? nest::Rule::yx : nest::Rule::xy;
    const nest::NestResult r = nest::nest(L, opt);
    const nest::Rule rule = r.rule;

    // (1) the layout document certifies feasible through certify's own reader
    nest::Instance in;
    in.layout = L;
    in.path = "prop";
    certify::ReadRequest rq;
    rq.layout_path = "prop";
    const std::vector<Layout> back = certify::read_layouts(parse_json_exact(dump(nest::to_layout_document(r, in)), "doc"), rq);
    RC_ASSERT(back.size() == 1u);
    const certify::Report rep = certify::certify(back[0], {});
    RC_ASSERT(rep.verdict == certify::Verdict::feasible);
    RC_ASSERT(rep.metrics.placed_area == r.placed_area);

    // (2) brute force over the reference feasible set, step by step
    Polygon sheet = L.containers[0].shape;
    if (strip) {
      Rational len = 1;
      for (const certify::ItemType& it : L.items) {
        const Box2 b = bounding_box(it.shape);
        len += (b.max.x - b.min.x + b.max.y - b.min.y) * it.demand;
      }
      sheet = make_polygon({{0, 0}, {len, 0}, {len, *L.strip_height}, {0, *L.strip_height}}, {});
    }
    // the order, recomputed here: area descending, ties by input index, copies consecutive
    std::vector<size_t> types(L.items.size());
    for (size_t t = 0; t < types.size(); ++t) types[t] = t;
    std::stable_sort(types.begin(), types.end(), [&](size_t a, size_t b) { return area(L.items[a].shape) > area(L.items[b].shape); });
    std::vector<Polygon> placed;
    size_t next_placed = 0, next_unplaced = 0;
    for (size_t t : types)
      for (long copy = 0; copy < L.items[t].demand; ++copy) {
        const certify::ItemType& it = L.items[t];
        bool have = false;
        Point2 best_key, best_p;
        Rational best_rot;
        for (const Rational& deg : *it.orientations) {
          const int k = static_cast<int>(mpz_class(Rational(deg / 90).get_num()).get_si());
          const Polygon shape = rotated_quarter_turns(it.shape, k);
          const FeasibleResult fr = feasible_set_reference(FeasibleProblem{sheet, placed, shape, 0});
          bool found;
          const Point2 p0 = lexmin(fr.feasible, rule, found);
          if (!found) continue;
          const Box2 b = bounding_box(shape);
          const Point2 key{p0.x + b.min.x, p0.y + b.min.y};
          const bool less = rule == nest::Rule::xy ? (key.x < best_key.x || (key.x == best_key.x && key.y < best_key.y))
                                                   : (key.y < best_key.y || (key.y == best_key.y && key.x < best_key.x));
          if (!have || less) have = true, best_key = key, best_p = p0, best_rot = deg;
        }
        if (!have) {  // no rotation fits: the nester must list this copy as unplaced (no_fit)
          RC_ASSERT(next_unplaced < r.unplaced.size());
          RC_ASSERT(r.unplaced[next_unplaced].item == t);
          RC_ASSERT(r.unplaced[next_unplaced].copy == copy);
          RC_ASSERT(r.unplaced[next_unplaced].reason == nest::UnplacedReason::no_fit);
          ++next_unplaced;
          continue;
        }
        RC_ASSERT(next_placed < r.placements.size());
        const nest::PlacedPart& p = r.placements[next_placed++];
        RC_ASSERT(p.item == t);
        RC_ASSERT(p.copy == copy);
        RC_ASSERT(best_rot == p.rotation_deg);
        RC_ASSERT(best_p == p.translation);
        placed.push_back(p.placed);
      }
    RC_ASSERT(next_placed == r.placements.size());
    RC_ASSERT(next_unplaced == r.unplaced.size());
    RC_TAG(strip ? "strip" : "sheet");
    bool lower = false;
    for (const nest::PlacedPart& p : r.placements) lower = lower || p.dimension < 2;
    RC_TAG(lower ? "lower-dimensional p*" : "2D p* only");
    RC_TAG(r.unplaced.empty() ? "all placed" : "some unplaced");
  });
}

namespace {

// Rim contact by a second method (boundary mode, docs/nest.md §9): the generated sheets are axis
// rectangles (with an axis hole), so only horizontal / vertical part edges can lie on the rim, and
// the contact is Σ of 1D interval overlaps on equal lines: rational, no square roots.
Rational axis_contact(const Polygon& sheet, const Polygon& part) {
  std::vector<std::pair<Point2, Point2>> rim, edges;
  auto ring_edges = [](const Ring& r, std::vector<std::pair<Point2, Point2>>& out) {
    for (size_t i = 0; i < r.size(); ++i) out.emplace_back(r[i], r[(i + 1) % r.size()]);
  };
  ring_edges(sheet.outer, rim);
  for (const Ring& h : sheet.holes) ring_edges(h, rim);
  ring_edges(part.outer, edges);
  for (const Ring& h : part.holes) ring_edges(h, edges);
  Rational c = 0;
  for (const auto& [u, v] : edges)
    for (const auto& [a, b] : rim) {
      Rational lo, hi;
      if (u.y == v.y && a.y == b.y && u.y == a.y) {
        lo = std::max(std::min(u.x, v.x), std::min(a.x, b.x));
        hi = std::min(std::max(u.x, v.x), std::max(a.x, b.x));
      } else if (u.x == v.x && a.x == b.x && u.x == a.x) {
        lo = std::max(std::min(u.y, v.y), std::min(a.y, b.y));
        hi = std::min(std::max(u.y, v.y), std::max(a.y, b.y));
      } else {
        continue;
      }
      if (lo < hi) c += hi - lo;
    }
  return c;
}

// The perimeter when every edge is axis-parallel (rational), else nullopt.
std::optional<Rational> axis_perimeter(const Polygon& p) {
  Rational s = 0;
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point2& u = r[i];
      const Point2& v = r[(i + 1) % r.size()];
      if (u.x != v.x && u.y != v.y) return false;
      s += abs(Rational(v.x - u.x)) + abs(Rational(v.y - u.y));
    }
    return true;
  };
  if (!ring(p.outer)) return std::nullopt;
  for (const Ring& h : p.holes)
    if (!ring(h)) return std::nullopt;
  return s;
}

}  // namespace

TEST_CASE("nest properties: boundary mode certifies; its choice beats every rotation's p* in contact", "[property][nest][boundary]") {
  rc::prop("boundary", [] {
    const Frame f = gen_frame();
    const int W = *rc::gen::inRange(3, 8), H = *rc::gen::inRange(2, 6);
    Layout L;
    L.name = "prop";
    L.format = "packoracle";
    L.kind = LayoutKind::sheet;
    certify::Container c;
    c.id = "sheet";
    std::vector<Ring> holes;
    if (W >= 5 && H >= 4 && *rc::gen::inRange(0, 3) == 0) holes.push_back({f(2, 1), f(2, 2), f(3, 2), f(3, 1)});
    c.shape = make_polygon({f(0, 0), f(W, 0), f(W, H), f(0, H)}, holes);
    L.containers.push_back(c);
    const int ntypes = *rc::gen::inRange(1, 4);
    long copies = 0;
    for (int t = 0; t < ntypes; ++t) {
      certify::ItemType it;
      it.id = std::to_string(t);
      it.shape = gen_piece(Frame{f.s, f.ox * (t % 2), f.oy * (t % 2)}, *rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4));
      it.demand = *rc::gen::inRange(1, 3);
      copies += it.demand;
      std::vector<Rational> rots;
      const int first = *rc::gen::inRange(0, 4), n = *rc::gen::inRange(1, 3);
      for (int k = 0; k < n; ++k) rots.push_back(90 * ((first + k) % 4));
      it.orientations = rots;
      L.items.push_back(it);
    }
    RC_PRE(copies <= 4);
    nest::Options opt;
    opt.mode = nest::Mode::boundary;
    opt.kappa = *rc::gen::element(Rational(0), ratio(1, 4), ratio(1, 2));
    if (*rc::gen::inRange(0, 4) == 0) opt.rule = nest::Rule::xy;
    const nest::NestResult r = nest::nest(L, opt);

    // (1) the layout document certifies feasible through certify's own reader
    nest::Instance in;
    in.layout = L;
    in.path = "prop";
    certify::ReadRequest rq;
    rq.layout_path = "prop";
    const std::vector<Layout> back = certify::read_layouts(parse_json_exact(dump(nest::to_layout_document(r, in)), "doc"), rq);
    RC_ASSERT(back.size() == 1u);
    RC_ASSERT(certify::certify(back[0], {}).verdict == certify::Verdict::feasible);

    // (2) per step, against feasible_set_reference given the parts placed before: a boundary
    // placement has contact ≥ that of every rotation's exact p*; a fallback has p* and every
    // rotation's p* below the acceptance threshold (when the perimeter is rational)
    const Polygon& sheet = L.containers[0].shape;
    const std::optional<Rational> P = axis_perimeter(sheet);
    std::vector<Polygon> placed;
    bool any_boundary = false;
    for (const nest::PlacedPart& p : r.placements) {
      const certify::ItemType& it = L.items[p.item];
      const Rational mine = axis_contact(sheet, p.placed);
      const std::optional<Rational> per = axis_perimeter(it.shape);
      for (const Rational& deg : *it.orientations) {
        const int k = static_cast<int>(mpz_class(Rational(deg / 90).get_num()).get_si());
        const Polygon shape = rotated_quarter_turns(it.shape, k);
        bool found;
        const Point2 p0 = lexmin(feasible_set_reference(FeasibleProblem{sheet, placed, shape, 0}).feasible, r.rule, found);
        if (!found) continue;
        const Rational other = axis_contact(sheet, translated(shape, p0));
        if (p.by_boundary) RC_ASSERT(mine >= other);
        else if (per && P && opt.kappa > 0) RC_ASSERT(other < opt.kappa * std::min(*per, *P));  // κ = 0: only rim-full skips fall back
      }
      if (p.by_boundary && per && P) RC_ASSERT(mine >= opt.kappa * std::min(*per, *P));
      any_boundary = any_boundary || p.by_boundary;
      placed.push_back(p.placed);
    }
    RC_TAG(any_boundary ? "some boundary placement" : "bottom-left only");
  });
}
