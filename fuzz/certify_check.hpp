// fuzz/certify_check.hpp — the independent re-check of a certify::Report (fuzz_certify and the layout
// readers). For every placement with an exact (quarter-turn) rotation the harness poses the item itself
// (its own (x,y) -> R_k (x,y) + t) and checks: each witness lies where the violation says, by exact
// point location; overlap areas equal the exact Boolean intersection area; and a `feasible` verdict
// means every pair has zero intersection area and every item lies in its container (predicates'
// `contains`, Booleans for the holes) — a second exact method, not certify's own pipeline.
#pragma once
#include <optional>
#include <variant>
#include <vector>

#include "fuzz/fuzz_common.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/predicates.hpp"

namespace fuzz {

inline packoracle::Polygon quarter_posed(const packoracle::Polygon& p, int k, const packoracle::Point2& t) {
  auto map = [&](const packoracle::Ring& r) {
    packoracle::Ring out;
    for (const packoracle::Point2& v : r) {
      packoracle::Rational x = v.x, y = v.y;
      for (int i = 0; i < k; ++i) std::swap(x, y), x = -x;  // (x, y) -> (-y, x)
      out.push_back({x + t.x, y + t.y});
    }
    return out;
  };
  packoracle::Polygon q;
  q.outer = map(p.outer);
  for (const packoracle::Ring& h : p.holes) q.holes.push_back(map(h));
  return q;
}

// The exactly posed polygon of placement i, or nullopt (non-quarter-turn rotation / bad index).
inline std::optional<packoracle::Polygon> exact_posed(const packoracle::certify::Layout& L, size_t i) {
  const auto& pl = L.placements[i];
  if (pl.placed) return *pl.placed;
  if (pl.item >= L.items.size()) return std::nullopt;
  const packoracle::Rational q = packoracle::certify::reduce_degrees(pl.rotation_deg) / 90;
  if (q.get_den() != 1) return std::nullopt;
  return quarter_posed(L.items[pl.item].shape, static_cast<int>(q.get_num().get_si()), pl.translation);
}

inline bool small_layout(const packoracle::certify::Layout& L, size_t max_vertices) {
  size_t n = 0;
  auto count = [&](const packoracle::Polygon& p) {
    n += p.outer.size();
    for (const auto& h : p.holes) n += h.size();
  };
  for (const auto& pl : L.placements) {
    if (pl.placed) count(*pl.placed);
    else if (pl.item < L.items.size()) count(L.items[pl.item].shape);
  }
  for (const auto& c : L.containers) count(c.shape);
  return n <= max_vertices && L.placements.size() <= 12;
}

inline void check_report(const packoracle::certify::Layout& L, const packoracle::certify::Report& rep) {
  using namespace packoracle;
  using namespace packoracle::certify;
  const size_t n = L.placements.size();
  std::vector<std::optional<Polygon>> posed(n);
  bool all_exact = true;
  for (size_t i = 0; i < n; ++i) {
    posed[i] = exact_posed(L, i);
    all_exact = all_exact && posed[i].has_value();
  }
  auto container_of = [&](size_t i) -> const Container* {
    const size_t c = L.placements[i].container;
    return c < L.containers.size() ? &L.containers[c] : nullptr;
  };
  auto inside = [](const Point2& w, const Polygon& p) { return locate(w, p) == Location::inside; };
  for (const Violation& v : rep.violations) {
    if (const auto* o = std::get_if<OverlapViolation>(&v)) {
      const auto& a = posed.at(o->items[0]);
      const auto& b = posed.at(o->items[1]);
      if (!a || !b) continue;
      FUZZ_CHECK(inside(o->witness, *a) && inside(o->witness, *b), "overlap witness not strictly inside both items");
      if (const auto* r = std::get_if<Rational>(&o->area))
        FUZZ_CHECK(*r == intersection_area(*a, *b) && *r > 0, "overlap area differs from the Boolean intersection area");
    } else if (const auto* o = std::get_if<OutsideViolation>(&v)) {
      const auto& a = posed.at(o->item);
      const Container* c = container_of(o->item);
      if (!a || !c) continue;
      FUZZ_CHECK(inside(o->witness, *a), "outside witness not strictly inside the item");
      FUZZ_CHECK(locate(o->witness, c->shape.outer) == Location::outside, "outside witness not outside the container");
    } else if (const auto* o = std::get_if<HoleViolation>(&v)) {
      const auto& a = posed.at(o->item);
      const Container* c = container_of(o->item);
      if (!a || !c || o->hole >= c->shape.holes.size()) continue;
      FUZZ_CHECK(inside(o->witness, *a) && locate(o->witness, c->shape.holes[o->hole]) == Location::inside,
                 "hole witness not strictly inside item and hole");
    } else if (const auto* o = std::get_if<TouchingViolation>(&v)) {
      const auto& a = posed.at(o->items[0]);
      const auto& b = posed.at(o->items[1]);
      if (!a || !b || !o->contact) continue;
      FUZZ_CHECK(locate(*o->contact, *a) != Location::outside && locate(*o->contact, *b) != Location::outside,
                 "touching contact point not on both items");
    }
  }
  if (rep.verdict != Verdict::feasible || !all_exact) return;
  for (size_t i = 0; i < n; ++i) {
    const Container* c = container_of(i);
    FUZZ_CHECK(c != nullptr, "feasible layout with a placement in no container");
    FUZZ_CHECK(contains(Polygon{c->shape.outer, {}}, *posed[i]),
               "feasible, but an item is not inside its container's outer ring");
    for (const Ring& h : c->shape.holes) {
      Ring hr(h.rbegin(), h.rend());  // the hole as a CCW polygon
      FUZZ_CHECK(intersection_area(Polygon{hr, {}}, *posed[i]) == 0, "feasible, but an item overlaps a container hole");
    }
    for (size_t j = i + 1; j < n; ++j)
      if (L.placements[i].container == L.placements[j].container)
        FUZZ_CHECK(intersection_area(*posed[i], *posed[j]) == 0, "feasible, but two items overlap (Boolean area > 0)");
  }
}

}  // namespace fuzz
