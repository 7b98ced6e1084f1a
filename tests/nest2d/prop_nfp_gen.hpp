// RapidCheck generators for the NFP / IFP properties (issue #2): simple polygons with exact
// rational vertices and MANY exact degeneracies (shared directions, collinear edges, half-integer
// grids), with and without holes.
#pragma once
#include <rapidcheck.h>

#include <array>
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::test {

// n/d in canonical form (mpq_class(n, d) is NOT canonicalized by GMP)
inline Rational frac(long n, long d) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

// Star-shaped polygon around `c`: vertices r_i·d_i at a subset of 16 grid directions sorted by
// angle (every angular gap < π, so the ring is simple), radii in {1/2, 1, 3/2, 2}; optionally a
// diamond hole around the centre (kept only if make_polygon accepts it).
inline rc::Gen<Polygon> gen_star(int max_radius_halves = 4, bool allow_hole = true) {
  return rc::gen::exec([=]() {
    static const std::array<std::array<int, 2>, 16> dirs{{{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                                                         {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}}};
    std::vector<int> chosen;
    while (true) {
      chosen.clear();
      for (int i = 0; i < 16; ++i)
        if (*rc::gen::inRange(0, 3) == 0) chosen.push_back(i);
      if (chosen.size() < 3) continue;
      bool ok = true;
      for (size_t k = 0; k < chosen.size(); ++k) {
        const int gap = (chosen[(k + 1) % chosen.size()] - chosen[k] + 16) % 16;
        if (gap >= 8 || (chosen.size() == 1)) ok = false;
      }
      if (ok) break;
    }
    const int cx = *rc::gen::inRange(-2, 3), cy = *rc::gen::inRange(-2, 3);
    Ring outer;
    for (int i : chosen) {
      const Rational r = frac(*rc::gen::inRange(1, max_radius_halves + 1), 2);
      outer.push_back({cx + r * dirs[i][0], cy + r * dirs[i][1]});
    }
    std::vector<Ring> holes;
    if (allow_hole && *rc::gen::inRange(0, 3) == 0) {
      const Rational h(1, 8);
      holes.push_back({{cx + h, Rational(cy)}, {Rational(cx), cy + h}, {cx - h, Rational(cy)}, {Rational(cx), cy - h}});
      try {
        return make_polygon(outer, holes);
      } catch (const Error&) {
        holes.clear();
      }
    }
    return make_polygon(outer, holes);
  });
}

// Orthogonal polygon on the integer grid (scaled by `scale`): columns i = 0..w−1 with bottom b_i and
// top t_i, consecutive columns overlapping in y; optionally one unit-cell hole (kept if valid).
inline rc::Gen<Polygon> gen_ortho(int max_w = 4, bool allow_hole = true) {
  return rc::gen::exec([=]() {
    const int w = *rc::gen::inRange(1, max_w + 1);
    std::vector<int> b(w), t(w);
    for (int i = 0; i < w; ++i) {
      while (true) {
        b[i] = *rc::gen::inRange(0, 3);
        t[i] = b[i] + *rc::gen::inRange(1, 4);
        if (i == 0 || (b[i] < t[i - 1] && b[i - 1] < t[i])) break;
      }
    }
    Ring outer;
    for (int i = 0; i < w; ++i) {
      outer.push_back({Rational(i), Rational(b[i])});
      outer.push_back({Rational(i + 1), Rational(b[i])});
    }
    for (int i = w - 1; i >= 0; --i) {
      outer.push_back({Rational(i + 1), Rational(t[i])});
      outer.push_back({Rational(i), Rational(t[i])});
    }
    // drop duplicate consecutive points and straight vertices are fine (make_polygon keeps them)
    Ring clean;
    for (const Point2& p : outer)
      if (clean.empty() || clean.back() != p) clean.push_back(p);
    while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
    const Rational s = *rc::gen::element(Rational(1), Rational(1, 2), Rational(2));
    for (Point2& p : clean) p = {p.x * s, p.y * s};
    if (allow_hole && *rc::gen::inRange(0, 3) == 0) {
      // a hole of half a cell, centred in a random cell
      const int i = *rc::gen::inRange(0, w);
      const int y = *rc::gen::inRange(b[i], t[i]);
      const Rational q(1, 4);
      Ring h{{(i + q) * s, (y + q) * s}, {(i + 3 * q) * s, (y + q) * s}, {(i + 3 * q) * s, (y + 3 * q) * s}, {(i + q) * s, (y + 3 * q) * s}};
      try {
        return make_polygon(clean, {h});
      } catch (const Error&) {
      }
    }
    return make_polygon(clean, {});
  });
}

// A comb: unit columns on a base, tops 1 or 3 — slots of exact integer widths 1, 2, ...
inline rc::Gen<Polygon> gen_comb(int max_w = 6) {
  return rc::gen::exec([=]() {
    const int w = *rc::gen::inRange(3, max_w + 1);
    Ring outer{{Rational(0), Rational(0)}, {Rational(w), Rational(0)}};
    for (int i = w - 1; i >= 0; --i) {
      const int t = (i == 0 || i == w - 1) ? 3 : *rc::gen::element(1, 3);
      outer.push_back({Rational(i + 1), Rational(t)});
      outer.push_back({Rational(i), Rational(t)});
    }
    Ring clean;
    for (const Point2& p : outer)
      if (clean.empty() || clean.back() != p) clean.push_back(p);
    return make_polygon(clean, {});
  });
}

inline rc::Gen<Polygon> gen_polygon(int size = 4) {
  return rc::gen::oneOf(gen_star(size), gen_ortho(size));
}

inline std::string describe(const Polygon& p) {
  std::string s = "[";
  auto ring = [&](const Ring& r) {
    s += "[";
    for (const Point2& v : r) s += "[" + to_string(v.x) + "," + to_string(v.y) + "]";
    s += "]";
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return s + "]";
}

}  // namespace packoracle::test
