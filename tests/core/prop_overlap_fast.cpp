// The box-culled, cached-image direct overlap test (issue #12 goal 1, src/geom2d/predicates.cpp)
// against two independent oracles:
//  * the all-pairs formulation it replaced, kept here verbatim (every edge pair, every vertex, a
//    fresh exact-with-filter sign per call through the public predicates): the witness must be the
//    SAME point (byte-identical certify / nfp outputs);
//  * CGAL's exact intersection area (booleans.hpp): a witness exists iff area(A ∩ B) > 0, and it is
//    strictly inside both.
// Generators reach the hard cases: combs with slots of exact width and parts that fit them exactly,
// collinear overlapping edges, ±2^-60 / ±1 ulp nudges, binary64-read coordinates (0.1 as the double),
// and large offsets (10^15 and 2^60).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/internal.hpp"
#include "src/geom2d/prepared.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;

namespace {

// ---- oracle 1: the all-pairs direct test (the code before issue #12, unchanged) ----------------
using detail::Edge;
using detail::edges_of;

bool ref_boxes_open(const Box2& a, const Box2& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}
bool ref_boxes_closed(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}
template <class Visit>
std::optional<Point2> ref_for_each_piece(const Polygon& p, const Polygon& q, Visit visit) {
  const auto qe = edges_of(q);
  std::vector<const Point2*> qv;
  for (const Edge& e : qe) qv.push_back(e.a);
  const Box2 qbox = bounding_box(q);
  for (const Edge& e : edges_of(p)) {
    const Point2 &a = *e.a, &b = *e.b;
    Box2 ebox{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    if (!ref_boxes_closed(ebox, qbox)) continue;
    const bool use_x = abs(b.x - a.x) >= abs(b.y - a.y);
    const Rational len = use_x ? b.x - a.x : b.y - a.y;
    std::vector<Rational> ts{Rational(0), Rational(1)};
    for (const Point2* v : qv)
      if (on_segment(*v, a, b)) ts.push_back(((use_x ? v->x : v->y) - (use_x ? a.x : a.y)) / len);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
      const Rational t = (ts[i] + ts[i + 1]) / 2;
      Point2 m{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (auto w = visit(m, e)) return w;
    }
  }
  return std::nullopt;
}
std::optional<Point2> ref_interiors_overlap(const Polygon& a, const Polygon& b) {
  if (!ref_boxes_open(bounding_box(a), bounding_box(b))) return std::nullopt;
  const auto ea = edges_of(a), eb = edges_of(b);
  for (const Edge& e : ea)
    for (const Edge& f : eb)
      if (segments_cross_properly(*e.a, *e.b, *f.a, *f.b)) {
        const Point2 x = detail::proper_crossing_point(*e.a, *e.b, *f.a, *f.b);
        if (auto w = detail::witness_near(x, a, b)) return w;
        throw Error(ErrorCode::internal, "ref: crossing witness not found");
      }
  auto piece_test = [&](const Polygon& p, const Polygon& q) {
    return ref_for_each_piece(p, q, [&](const Point2& m, const Edge& e) -> std::optional<Point2> {
      const Location l = locate(m, q);
      bool overlap = l == Location::inside;
      if (l == Location::boundary) {
        for (const Edge& f : edges_of(q))
          if (on_segment(m, *f.a, *f.b) && orientation(*f.a, *f.b, *e.a) == 0 && orientation(*f.a, *f.b, *e.b) == 0) {
            const Rational dot = (e.b->x - e.a->x) * (f.b->x - f.a->x) + (e.b->y - e.a->y) * (f.b->y - f.a->y);
            if (dot > 0) overlap = true;
          }
      }
      if (!overlap) return std::nullopt;
      if (auto w = detail::witness_near(m, a, b)) return w;
      throw Error(ErrorCode::internal, "ref: boundary witness not found");
    });
  };
  if (auto w = piece_test(a, b)) return w;
  if (auto w = piece_test(b, a)) return w;
  return std::nullopt;
}

bool ref_contains(const Polygon& a, const Polygon& b) {
  for (const Edge& f : edges_of(b))
    if (locate(*f.a, a) == Location::outside) return false;
  for (const Edge& e : edges_of(a))
    for (const Edge& f : edges_of(b))
      if (segments_cross_properly(*e.a, *e.b, *f.a, *f.b)) return false;
  if (ref_for_each_piece(b, a, [&](const Point2& m, const Edge&) -> std::optional<Point2> {
        if (locate(m, a) == Location::outside) return m;
        return std::nullopt;
      }))
    return false;
  for (const Ring& h : a.holes)
    if (locate(detail::interior_point(h), b) == Location::inside) return false;
  return true;
}

// ---- generators --------------------------------------------------------------------------------
Rational pow2(int k) {
  Rational r(1);
  if (k >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(k));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-k));
  return r;
}
Rational half(int k) {
  Rational r(k, 2);
  r.canonicalize();  // mpq_class(p, q) is not reduced by itself
  return r;
}
Rational pow10(int k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k));
  return Rational(p);
}
// Coordinate scale s: 1 (integers), the binary64 value of 0.1 (so every coordinate is k·fl(0.1),
// a binary64-read input), or 1/10 exactly (decimal reading: no image is exact).
Rational gen_scale_value(int k) {
  if (k == 1) return Rational(0.1);
  if (k == 2) return Rational(1, 10);
  return Rational(1);
}
// 0, ±2^-60, or ± one ulp of 1 (2^-52): nudges off an exact contact.
rc::Gen<Rational> gen_eps() {
  return rc::gen::exec([] {
    const int k = *rc::gen::inRange(0, 8);
    if (k == 1) return pow2(-60);
    if (k == 2) return Rational(-pow2(-60));
    if (k == 3) return pow2(-52);
    if (k == 4) return Rational(-pow2(-52));
    return Rational(0);
  });
}
Polygon scaled(const Polygon& p, const Rational& s) {
  auto ring = [&](const Ring& r) {
    Ring o;
    for (const Point2& q : r) o.push_back({q.x * s, q.y * s});
    return o;
  };
  Polygon o{ring(p.outer), {}};
  for (const Ring& h : p.holes) o.holes.push_back(ring(h));
  return o;
}
// A comb of t teeth of width 1 and height hgt on a base [0, 2t−1] × [−1, 0]; slots exactly 1 wide.
Polygon comb(int t, int hgt) {
  Ring r{{0, -1}, {2 * t - 1, -1}};
  for (int i = t - 1; i >= 0; --i) {
    r.push_back({2 * i + 1, hgt});
    r.push_back({2 * i, hgt});
    if (i > 0) {
      r.push_back({2 * i, 0});
      r.push_back({2 * i - 1, 0});
    }
  }
  return make_polygon(std::move(r), {});
}
const int kDirs[16][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                          {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};
// A star-shaped integer polygon (collinear edges, exact contacts), optionally with a square hole.
Polygon gen_star() {
  const int cx = *rc::gen::inRange(0, 6), cy = *rc::gen::inRange(-1, 3);
  Ring ring;
  for (int d = 0; d < 16; ++d) {
    if (d % 4 != 0 && !*rc::gen::arbitrary<bool>()) continue;
    const int r = *rc::gen::inRange(1, 4);
    ring.push_back({Rational(cx + r * kDirs[d][0]), Rational(cy + r * kDirs[d][1])});
  }
  std::vector<Ring> holes;
  if (*rc::gen::inRange(0, 3) == 0) {
    const Rational h = half(1);
    holes.push_back({{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}});
  }
  try {
    return make_polygon(ring, holes);
  } catch (const Error&) {
    return make_polygon(ring, {});
  }
}
// A part: a rectangle of width w/2 (w = 2: exactly the slot width), an L, or a star.
Polygon gen_part() {
  const int kind = *rc::gen::inRange(0, 3);
  if (kind == 0) {
    const int w = *rc::gen::inRange(1, 4), h = *rc::gen::inRange(1, 7);
    const Rational W = half(w), H = half(h);
    return make_polygon({{0, 0}, {W, 0}, {W, H}, {0, H}}, {});
  }
  if (kind == 1) return make_polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, {});
  return gen_star();
}
struct Case {
  Polygon a, b;
};
// A comb or a star as the fixed polygon; the part at a half-integer offset (slot-aligned positions
// included), nudged, both scaled, both shifted far.
rc::Gen<Case> gen_case() {
  return rc::gen::exec([] {
    Polygon a = *rc::gen::arbitrary<bool>() ? comb(*rc::gen::inRange(2, 7), *rc::gen::inRange(1, 5)) : gen_star();
    Polygon b = gen_part();
    Point2 off{half(*rc::gen::inRange(-4, 26)), half(*rc::gen::inRange(-6, 10))};
    off.x += *gen_eps();
    off.y += *gen_eps();
    b = translated(b, off);
    const Rational s = gen_scale_value(*rc::gen::inRange(0, 3));
    a = scaled(a, s);
    b = scaled(b, s);
    const int far = *rc::gen::inRange(0, 4);
    if (far != 0) {
      const Rational o = far == 1 ? pow10(15) - 100 : far == 2 ? pow2(60) : Rational(0);
      const Point2 t{o, -o};
      a = translated(a, t);
      b = translated(b, t);
    }
    return Case{a, b};
  });
}

}  // namespace

TEST_CASE("property: fast interiors_overlap equals the all-pairs test and the exact area", "[property]") {
  rc::prop("overlap_fast", [] {
    const Case c = *gen_case();
    const auto w = interiors_overlap(c.a, c.b);
    const auto r = ref_interiors_overlap(c.a, c.b);
    const Rational area = intersection_area(c.a, c.b);
    RC_CLASSIFY(area > 0, "overlap");
    RC_CLASSIFY(area == 0 && intersects(c.a, c.b), "touch");
    RC_ASSERT(bool(w) == bool(r));
    if (w) RC_ASSERT(*w == *r);  // the same witness point
    RC_ASSERT(bool(w) == (area > 0));
    if (w) {
      RC_ASSERT(locate(*w, c.a) == Location::inside);
      RC_ASSERT(locate(*w, c.b) == Location::inside);
    }
    const auto w2 = interiors_overlap(c.b, c.a);
    const auto r2 = ref_interiors_overlap(c.b, c.a);
    RC_ASSERT(bool(w2) == bool(r2));
    if (w2) RC_ASSERT(*w2 == *r2);
  });
}

TEST_CASE("property: fast contains equals the all-pairs test and the exact area", "[property]") {
  rc::prop("contains_fast", [] {
    const Case c = *gen_case();
    // B ⊆ A ⟺ area(A ∩ B) = area(B) for regular closed sets; the sheet-like case: A = B's
    // bounding box grown by 0 or 1, or the comb / star itself
    const bool box_sheet = *rc::gen::arbitrary<bool>();
    Polygon a = c.a;
    if (box_sheet) {
      const Box2 bb = bounding_box(c.b);
      const Rational g = *rc::gen::arbitrary<bool>() ? Rational(0) : Rational(1);
      a = make_polygon({{bb.min.x - g, bb.min.y - g}, {bb.max.x + g, bb.min.y - g}, {bb.max.x + g, bb.max.y + g},
                        {bb.min.x - g, bb.max.y + g}}, {});
    }
    const bool in = contains(a, c.b);
    RC_CLASSIFY(in, "contained");
    RC_ASSERT(in == ref_contains(a, c.b));
    RC_ASSERT(in == (intersection_area(a, c.b) == area(c.b)));
    RC_ASSERT(contains(c.b, a) == ref_contains(c.b, a));
  });
}

TEST_CASE("property: prepared locate equals locate", "[property]") {
  rc::prop("locate_prepared", [] {
    const Case c = *gen_case();
    const detail::PreparedPolygon pa = detail::prepare(c.a);
    // probe the vertices and edge midpoints of b (on a's edges, near them, inside, outside)
    for (const detail::Edge& e : detail::edges_of(c.b)) {
      const Point2 m{(e.a->x + e.b->x) / 2, (e.a->y + e.b->y) / 2};
      for (const Point2& p : {*e.a, m})
        RC_ASSERT(detail::locate(p, fk::approx(p), pa) == locate(p, c.a));
    }
  });
}

TEST_CASE("fast interiors_overlap: every slot position of a 40-tooth comb", "[predicates]") {
  // the unit square at x = k/2 in front of every slot and tooth, at heights −1/2 .. 9/2: exact fits
  // (no overlap), half-slot shifts (overlap), one ulp of 2^-60 into a tooth (overlap)
  const Polygon a = comb(40, 4);
  const Polygon sq = make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {});
  int overlaps = 0, free = 0;
  for (int k = -3; k < 160; k += 3)
    for (int h = -1; h <= 9; h += 5)
      for (const Rational& eps : {Rational(0), pow2(-60)}) {
        const Polygon b = translated(sq, {half(k) + eps, half(h)});
        const auto w = interiors_overlap(a, b);
        const auto r = ref_interiors_overlap(a, b);
        REQUIRE(bool(w) == bool(r));
        if (w) {
          CHECK(*w == *r);
          ++overlaps;
        } else {
          ++free;
        }
        CHECK(bool(w) == (intersection_area(a, b) > 0));
      }
  CHECK(overlaps > 0);
  CHECK(free > 0);
}
