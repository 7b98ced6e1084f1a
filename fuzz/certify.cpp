// fuzz_certify — certify::certify on small decoded layouts (issue #3, #13): a W×H sheet (sometimes
// with a square hole), 1–3 lattice item types, 1–5 placements with quarter turns (sometimes 45° or
// 30°: enclosed, witnesses then not re-checked) and lattice / fractional translations. Invariant:
// fuzz/certify_check.hpp — every witness re-verifies by exact point location in the harness's own
// posed polygons, overlap areas equal the Boolean intersection area, and `feasible` implies zero
// pairwise intersection area and containment.
#include "fuzz/certify_check.hpp"

using namespace packoracle;
using namespace packoracle::certify;

namespace {
Polygon rect(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1) {
  return make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {});
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    Layout L;
    L.name = "fuzz";
    L.format = "packoracle";
    L.kind = LayoutKind::sheet;
    Container c;
    c.id = "sheet";
    const long w = in.range(3, 12), h = in.range(3, 12);
    c.shape = rect(0, 0, w, h);
    c.is_rectangle = true;
    if (in.byte() % 4 == 0) {
      const Rational hx = in.coord(w - 2), hy = in.coord(h - 2);
      const Polygon hole = rect(hx, hy, hx + 1, hy + 1);
      c.shape = make_polygon(c.shape.outer, {Ring(hole.outer.rbegin(), hole.outer.rend())});
      c.is_rectangle = false;
    }
    L.containers.push_back(c);
    const int ntypes = static_cast<int>(in.range(1, 3));
    for (int i = 0; i < ntypes; ++i) {
      ItemType t;
      t.id = std::to_string(i);
      t.shape = fuzz::polygon(in, 4, 5, i == 0);
      t.demand = 0;
      L.items.push_back(std::move(t));
    }
    const int np = static_cast<int>(in.range(1, 5));
    for (int k = 0; k < np; ++k) {
      Placement p;
      p.item = static_cast<size_t>(in.range(0, ntypes - 1));
      const uint8_t r = in.byte() % 16;
      p.rotation_deg = r < 14 ? Rational(90 * (r % 4)) : Rational(r == 14 ? 45 : 30);
      p.translation = fuzz::point(in, std::max(w, h), 2);
      ++L.items[p.item].demand;
      L.placements.push_back(std::move(p));
    }
    if (in.byte() % 8 == 0) ++L.items[0].demand;  // a missing copy
    Options opt;
    opt.touching = in.byte() % 4 == 0 ? Touching::forbidden : Touching::allowed;
    opt.mpfr_bits = 64;
    fuzz::check_report(L, certify::certify(L, opt));
  });
}
