// IFP kernel (§1.3, issue #2 kernel 2; issue #14 "tests with teeth"): exact erosion with
// lower-dimensional parts, and the hull-vertex approximation (not a subset of the IFP on concave
// sheets). Oracles independent of the IFP code: IFP regions derived by hand (written as predicates
// on t), and a brute force over a rational grid of translations that checks contains(S, B+t) with
// the exact predicate of predicates.hpp, the grid containing the boundary of the hand-derived set.
#include <catch2/catch.hpp>

#include <fstream>
#include <functional>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/nest2d/region_compare.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

Polygon poly(Ring outer, std::vector<Ring> holes = {}) { return make_polygon(std::move(outer), std::move(holes)); }

// p ∈ region ⟺ B+p ⊆ S, at p
void check_point(const Region& r, const Polygon& s, const Polygon& b, const Point2& p, bool expected) {
  INFO("p = (" << to_string(p.x) << ", " << to_string(p.y) << ")");
  CHECK(contains_point(r, p) == expected);
  CHECK(contains(s, translated(b, p)) == expected);
}

Polygon l_shape(const Rational& s) {  // corridors of width s along both axes, length 10 s
  return poly({{0 * s, 0 * s}, {10 * s, 0 * s}, {10 * s, s}, {s, s}, {s, 10 * s}, {0 * s, 10 * s}});
}

// Brute force over the grid t = (lo + i/q, lo + j/q) ⊆ [lo, hi]²: region membership, the direct
// predicate contains(S, B+t), and (when given) the hand-derived predicate agree. Returns how many
// grid points are in the IFP (so a caller can see the grid was not vacuous).
using Hand = std::function<bool(const Point2&)>;
int grid_check(const Region& r, const Polygon& s, const Polygon& b, long lo, long hi, long q, const Hand& hand = {}) {
  int inside = 0;
  for (long i = lo * q; i <= hi * q; ++i)
    for (long j = lo * q; j <= hi * q; ++j) {
      Rational x(i, q), y(j, q);
      x.canonicalize();
      y.canonicalize();
      const Point2 t{x, y};
      const bool direct = contains(s, translated(b, t));
      INFO("t = (" << to_string(x) << ", " << to_string(y) << ")");
      CHECK(contains_point(r, t) == direct);
      if (hand) CHECK(hand(t) == direct);
      inside += direct;
    }
  return inside;
}

bool in_closed(const Rational& v, long lo, long hi) { return lo <= v && v <= hi; }

}  // namespace

TEST_CASE("ifp of a concave L sheet, unit square: the L of translations (hand-derived)", "[ifp]") {
  // S = [0,6]×[0,2] ∪ [0,2]×[0,6]. The unit square at t avoids the notch (2,6]² iff tx+1 ≤ 2 or
  // ty+1 ≤ 2, so IFP = [0,5]×[0,1] ∪ [0,1]×[0,5].
  const Polygon s = poly({P(0, 0), P(6, 0), P(6, 2), P(2, 2), P(2, 6), P(0, 6)}), b = rect(0, 0, 1, 1);
  const Region r = ifp(s, b);
  CHECK(same_region(r, Region{{poly({P(0, 0), P(5, 0), P(5, 1), P(1, 1), P(1, 5), P(0, 5)})}, {}, {}}));
  const Hand hand = [](const Point2& t) {
    return (in_closed(t.x, 0, 5) && in_closed(t.y, 0, 1)) || (in_closed(t.x, 0, 1) && in_closed(t.y, 0, 5));
  };
  CHECK(grid_check(r, s, b, -1, 7, 4, hand) > 0);
}

TEST_CASE("ifp of a U sheet with arms exactly the part's width: a face and two segments (hand-derived)",
          "[ifp][degenerate]") {
  // S = [0,7]×[0,2] ∪ [0,2]×[0,5] ∪ [5,7]×[0,5], B = [0,2]×[0,1]. Above y = 2 the part's x-range
  // [tx, tx+2] must lie in [0,2] or [5,7]: IFP = [0,5]×[0,1] ∪ {0}×[0,4] ∪ {5}×[0,4].
  const Polygon s = poly({P(0, 0), P(7, 0), P(7, 5), P(5, 5), P(5, 2), P(2, 2), P(2, 5), P(0, 5)}), b = rect(0, 0, 2, 1);
  const Region r = ifp(s, b);
  REQUIRE(r.faces.size() == 1);
  CHECK(area(r.faces[0]) == 5);
  CHECK(r.edges.size() == 2);
  const Hand hand = [](const Point2& t) {
    return (in_closed(t.x, 0, 5) && in_closed(t.y, 0, 1)) || ((t.x == 0 || t.x == 5) && in_closed(t.y, 0, 4));
  };
  CHECK(grid_check(r, s, b, -1, 7, 4, hand) > 0);
  check_point(r, s, b, P("0", "4"), true);
  check_point(r, s, b, P("0", "4.0000001"), false);
  check_point(r, s, b, P("0.0000001", "3"), false);
}

TEST_CASE("ifp of a part with a hole around the sheet's hole: one point (hand-derived)", "[ifp][degenerate]") {
  // S = [0,5]×[0,3] minus (2,3)×(1,2); B = [0,3]² minus (1,2)²: ty = 0 (height 3), and the bars of B
  // must miss (2,3): tx+1 ≤ 2 and tx+2 ≥ 3, so IFP = {(1,0)}.
  const Polygon s = poly({P(0, 0), P(5, 0), P(5, 3), P(0, 3)}, {{P(2, 1), P(2, 2), P(3, 2), P(3, 1)}});
  const Polygon b = poly({P(0, 0), P(3, 0), P(3, 3), P(0, 3)}, {{P(1, 1), P(1, 2), P(2, 2), P(2, 1)}});
  const Region r = ifp(s, b);
  CHECK(same_region(r, Region{{}, {}, {P(1, 0)}}));
  CHECK(grid_check(r, s, b, -1, 3, 8, [](const Point2& t) { return t == P(1, 0); }) == 1);
}

TEST_CASE("ifp of a unit square in a triangle: slanted boundary (hand-derived)", "[ifp]") {
  // S = {x, y ≥ 0, x + y ≤ 8}: the far corner (tx+1, ty+1) must satisfy x + y ≤ 8
  const Polygon s = poly({P(0, 0), P(8, 0), P(0, 8)}), b = rect(0, 0, 1, 1);
  const Region r = ifp(s, b);
  CHECK(same_region(r, Region{{poly({P(0, 0), P(6, 0), P(0, 6)})}, {}, {}}));
  CHECK(grid_check(r, s, b, -1, 8, 3, [](const Point2& t) { return t.x >= 0 && t.y >= 0 && t.x + t.y <= 6; }) > 0);
}

TEST_CASE("ifp of an L part in a comb sheet: brute force over the 1/4 grid", "[ifp]") {
  // teeth of width 1 and 2, a slanted roof; no hand formula, only the direct predicate
  const Polygon s = poly({P(0, 0), P(9, 0), P(9, 6), P(8, 7), P(7, 7), P(7, 3), P(6, 3), P(6, 7), P(4, 7), P(4, 3),
                          P(3, 3), P(3, 7), P(0, 7)});
  const Polygon b = poly({P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 3), P(0, 3)});
  const Region r = ifp(s, b);
  CHECK(grid_check(r, s, b, -1, 9, 4) > 0);
  CHECK(same_region(r, detail::ifp_generic(s, b)));
}

TEST_CASE("ifp of a rectangle in a rectangular sheet is a box (fast path == generic)", "[ifp]") {
  const Polygon s = rect(0, 0, 10, 4), b = poly({P(1, 1), P(3, 1), P(1, 2)});
  const Region r = ifp(s, b);
  REQUIRE(r.faces.size() == 1);
  CHECK(r.edges.empty());
  CHECK(r.points.empty());
  CHECK(same_region(r, Region{{rect(-1, -1, 7, 2)}, {}, {}}));
  CHECK(same_region(r, detail::ifp_generic(s, b)));
  check_point(r, s, b, P(-1, -1), true);
  check_point(r, s, b, P(7, 2), true);
  check_point(r, s, b, P("7", "201/100"), false);
}

TEST_CASE("part equal to the sheet: the IFP is one point", "[ifp][degenerate]") {
  {
    const Polygon s = rect(0, 0, 3, 2);
    const Region r = ifp(s, s), g = detail::ifp_generic(s, s);
    CHECK(r.faces.empty());
    CHECK(r.edges.empty());
    REQUIRE(r.points.size() == 1);
    CHECK(r.points[0] == P(0, 0));
    CHECK(same_region(r, g));
  }
  {  // non-convex sheet with a hole, the part equal to it, shifted: point = the shift
    const Polygon s = poly({P(0, 0), P(6, 0), P(6, 2), P(2, 2), P(2, 6), P(0, 6)}, {{P("1/2", "1/2"), P("1/2", "1"), P(1, 1), P("1", "1/2")}});
    const Polygon b = translated(s, P(-5, 7));
    const Region r = ifp(s, b);
    CHECK(r.faces.empty());
    CHECK(r.edges.empty());
    REQUIRE(r.points.size() == 1);
    CHECK(r.points[0] == P(5, -7));
    check_point(r, s, b, P(5, -7), true);
    check_point(r, s, b, P("5", "-69999/10000"), false);
  }
}

TEST_CASE("part exactly as wide as the corridors: the IFP is two segments", "[ifp][degenerate]") {
  for (const char* scale : {"1", "0.1", "1e-9", "1e9"}) {
    INFO("scale " << scale);
    const Rational u = Q(scale);
    const Polygon s = l_shape(u), b = poly({{0 * u, 0 * u}, {u, 0 * u}, {u, u}, {0 * u, u}});
    const Region r = ifp(s, b);
    CHECK(r.faces.empty());
    CHECK(r.points.empty());
    REQUIRE(r.edges.size() == 2);
    CHECK(r.edges[0].a == Point2{0 * u, 0 * u});
    CHECK(r.edges[0].b == Point2{0 * u, 9 * u});
    CHECK(r.edges[1].a == Point2{0 * u, 0 * u});
    CHECK(r.edges[1].b == Point2{9 * u, 0 * u});
    check_point(r, s, b, {4 * u, 0 * u}, true);
    check_point(r, s, b, {0 * u, 9 * u}, true);
    check_point(r, s, b, {u / 2, u / 2}, false);
    check_point(r, s, b, {9 * u + u / 1000000, 0 * u}, false);
  }
}

TEST_CASE("sheet with a hole: the IFP face has the grown hole", "[ifp]") {
  const Polygon s = poly({P(0, 0), P(5, 0), P(5, 5), P(0, 5)}, {{P(2, 2), P(2, 3), P(3, 3), P(3, 2)}});
  const Polygon b = rect(0, 0, 1, 1);
  const Region r = ifp(s, b);
  REQUIRE(r.faces.size() == 1);
  REQUIRE(r.faces[0].holes.size() == 1);
  CHECK(area(r.faces[0]) == 12);
  CHECK(r.edges.empty());
  CHECK(r.points.empty());
  check_point(r, s, b, P(1, 1), true);
  check_point(r, s, b, P("2", "3/2"), false);
  check_point(r, s, b, P(3, 3), true);
}

TEST_CASE("corridor between a hole and the outer ring of exact width: a segment beside a face", "[ifp][degenerate]") {
  // sheet [0,6]×[0,4] with hole [1,5]×[1,3]: ring corridors of width 1 all around; B the unit square
  const Polygon s = poly({P(0, 0), P(6, 0), P(6, 4), P(0, 4)}, {{P(1, 1), P(1, 3), P(5, 3), P(5, 1)}});
  const Polygon b = rect(0, 0, 1, 1);
  const Region r = ifp(s, b);
  CHECK(r.faces.empty());
  CHECK(r.points.empty());
  REQUIRE(r.edges.size() == 4);  // the rectangle loop (0,0)-(5,0)-(5,3)-(0,3)
  Region expected{{}, {{P(0, 0), P(0, 3)}, {P(0, 0), P(5, 0)}, {P(0, 3), P(5, 3)}, {P(5, 0), P(5, 3)}}, {}};
  CHECK(same_region(r, expected));
  check_point(r, s, b, P("5/2", "3"), true);
  check_point(r, s, b, P("5/2", "1/2"), false);
}

TEST_CASE("non-convex part with a hole in a non-convex sheet with a hole", "[ifp]") {
  const Polygon s = poly({P(0, 0), P(8, 0), P(8, 8), P(4, 8), P(4, 4), P(0, 4)}, {{P(6, 1), P(6, 2), P(7, 2), P(7, 1)}});
  const Polygon b = poly({P(0, 0), P(3, 0), P(3, 1), P(1, 1), P(1, 3), P(0, 3)}, {});
  const Region r = ifp(s, b);
  REQUIRE(!r.empty());
  for (const Point2& p : {P(0, 0), P(4, 4), P(5, 5), P(1, 1), P(5, 1), P(2, 0), P(4, 2), P(0, 1), P("9/2", "5")}) {
    INFO("p = (" << to_string(p.x) << ", " << to_string(p.y) << ")");
    CHECK(contains_point(r, p) == contains(s, translated(b, p)));
  }
}

TEST_CASE("ifp_hull equals ifp on a convex sheet", "[ifp]") {
  const Polygon s = poly({P(0, 0), P(9, 0), P(4, 8)});
  const Polygon b = poly({P(0, 0), P(2, 0), P(2, 2), P(1, 1), P(0, 2)});  // non-convex (notch at the top)
  const Region h = ifp_hull(s, b), r = ifp(s, b);
  REQUIRE(!r.empty());
  CHECK(same_region(h, r));
}

TEST_CASE("ifp_hull is not a subset of ifp on a concave sheet (witness point)", "[ifp]") {
  // The L of the synthetic counterexample (see ../shared/data/frahan2d): a thin diagonal bar whose
  // four hull vertices fit into both arms of the L while the bar crosses the notch.
  const Polygon s = poly({P(0, 0), P(10, 0), P(10, 4), P(4, 4), P(4, 10), P(0, 10)});
  const Polygon b = poly({P(0, 0), P("6.2", "-6.2"), P("6.4", "-6"), P("0.2", "0.2")});
  const Point2 t = P(2, 8);
  const Region h = ifp_hull(s, b), r = ifp(s, b);
  CHECK(contains_point(h, t));
  CHECK_FALSE(contains_point(r, t));
  CHECK_FALSE(contains(s, translated(b, t)));
  CHECK(locate(P("5.1", "4.9"), s) == Location::outside);  // the edge midpoint named by the fixture
  CHECK_FALSE(difference(h.faces, r.faces).empty());
}

TEST_CASE("ifp_hull ⊄ ifp on the shared frahan2d counterexample", "[corpus][ifp]") {
  const std::string path = data_root() + "/frahan2d/synthetic_hull_ifp_concave_counterexample.json";
  std::ifstream probe(path);
  if (!probe) {
    PACKORACLE_SKIP(path << " not found (set PACKORACLE_DATA)");
  }
  const Json doc = read_json_file(path);
  const Polygon s = read_shape(doc.at("sheet"), NumberModel::decimal, std::nullopt, "sheet");
  const Json& part = doc.at("parts").at(0);
  const Polygon b = make_polygon(read_ring(part.at("outer"), NumberModel::decimal, "part"), {});
  const Point2 t = P(2, 8);  // the translation named in "claimed.expected"
  CHECK(contains_point(ifp_hull(s, b), t));
  CHECK_FALSE(contains_point(ifp(s, b), t));
  CHECK_FALSE(contains(s, translated(b, t)));
}

TEST_CASE("ifp_hull equals its arrangement reference, including lower-dimensional parts", "[ifp][degenerate]") {
  const Polygon l = l_shape(1), unit = rect(0, 0, 1, 1);
  const Polygon diag = poly({P("0", "0"), P("6.2", "-6.2"), P("6.4", "-6"), P("0.2", "0.2")});
  const Polygon concave = poly({P("0", "0"), P("10", "0"), P("10", "4"), P("4", "4"), P("4", "10"), P("0", "10")});
  const Polygon notched = poly({P("0", "0"), P("2", "0"), P("2", "2"), P("1", "1"), P("0", "2")});
  {  // corridors of exact width: two segments, as for the true IFP (the unit square is convex)
    const Region h = ifp_hull(l, unit);
    CHECK(h.faces.empty());
    REQUIRE(h.edges.size() == 2);
    CHECK(same_region(h, detail::ifp_hull_reference(l, unit)));
    CHECK(same_region(h, ifp(l, unit)));
  }
  CHECK(same_region(ifp_hull(concave, diag), detail::ifp_hull_reference(concave, diag)));
  CHECK(same_region(ifp_hull(l, notched), detail::ifp_hull_reference(l, notched)));
  CHECK(same_region(ifp_hull(concave, notched), detail::ifp_hull_reference(concave, notched)));
}

// Regression: this input made classify_arrangement overflow the stack (CGAL landmark point location).
// Oracles: the hull IFP is {t : every hull vertex of B + t in S} (locate, the definition), the exact
// IFP is {t : contains(S, B+t)}; both checked at the region vertices of either and on a grid.
TEST_CASE("ifp_hull on the input that crashed classify_arrangement", "[ifp]") {
  const Json doc = read_json_file(fixture("nest2d/ifp_hull_classify_crash.json"));
  const Polygon s = read_shape(doc.at("sheet"), NumberModel::decimal, std::nullopt, "sheet");
  const Polygon b = read_shape(doc.at("moving"), NumberModel::decimal, std::nullopt, "moving");
  const Region h = ifp_hull(s, b), r = ifp(s, b);
  const Ring hull = convex_hull(b.outer);
  auto hull_member = [&](const Point2& t) {
    for (const Point2& v : hull)
      if (locate(Point2{v.x + t.x, v.y + t.y}, s) == Location::outside) return false;
    return true;
  };
  std::vector<Point2> probes;
  for (const Region* g : {&h, &r}) {
    for (const Polygon& f : g->faces)
      for (size_t i = 0; i < f.outer.size(); ++i) {
        const Point2 &p = f.outer[i], &q = f.outer[(i + 1) % f.outer.size()];
        probes.insert(probes.end(), {p, Point2{(p.x + q.x) / 2, (p.y + q.y) / 2}});
      }
    for (const Segment2& e : g->edges) probes.insert(probes.end(), {e.a, e.b});
    for (const Point2& p : g->points) probes.push_back(p);
  }
  const Box2 sb = bounding_box(s);
  for (long i = -16; i <= 16; ++i)
    for (long j = -16; j <= 16; ++j) {
      Rational x(i, 16), y(j, 16);
      x.canonicalize();
      y.canonicalize();
      probes.push_back({sb.min.x + (sb.max.x - sb.min.x) * (x + 1) / 2, sb.min.y + (sb.max.y - sb.min.y) * (y + 1) / 2});
    }
  int in_h = 0;
  for (const Point2& t : probes) {
    INFO("t = (" << to_string(t.x) << ", " << to_string(t.y) << ")");
    CHECK(contains_point(h, t) == hull_member(t));
    CHECK(contains_point(r, t) == contains(s, translated(b, t)));
    in_h += hull_member(t);
  }
  CHECK(in_h > 0);
  CHECK(same_region(h, detail::ifp_hull_reference(s, b)));
}

// Regression (issue #14, fresh seed 4263314934, shrunk): CGAL returns the hull IFP's face as one
// relatively simple ring through the pinch (-2,-3/2) twice; drop_collinear removed the straight
// pass of it, leaving a vertex inside an edge of its own ring (an invalid face that the Booleans
// then misread). Oracles: the arrangement reference, and ring validity checked directly (no vertex
// of a face in the relative interior of an edge of that face).
TEST_CASE("ifp_hull keeps a pinch vertex of a face that is straight on one pass", "[ifp][degenerate]") {
  const Polygon s = poly({P(-2, -3), P(-3, -3), P(-3, -2), P(-4, -3), P(-6, 0), P(-6, -2), P(-6, -4), P(-3, -5), P(-2, -5)},
                         {{P("-4", "-4.25"), P("-4.25", "-4"), P("-4", "-3.75"), P("-3.75", "-4")}});
  const Polygon b = poly({P("-1.5", "-2"), P("-1", "-1.5"), P("-1.5", "-1.5"), P("-2", "-1.5"), P("-2.5", "-1"),
                          P("-2.5", "-1.5"), P("-3", "-1.5"), P("-2.5", "-2"), P("-3", "-2.5"), P("-2.5", "-2.5"),
                          P("-2.5", "-3"), P("-2", "-2.5"), P("-1.5", "-3"), P("-1.5", "-2.5"), P("-1", "-2.5")},
                         {{P("-2", "-2.125"), P("-2.125", "-2"), P("-2", "-1.875"), P("-1.875", "-2")}});
  const Region h = ifp_hull(s, b);
  for (const Polygon& f : h.faces) {
    std::vector<const Ring*> rings{&f.outer};
    for (const Ring& g : f.holes) rings.push_back(&g);
    for (const Ring* g : rings)
      for (size_t i = 0; i < g->size(); ++i) {
        const Point2 &a = (*g)[i], &c = (*g)[(i + 1) % g->size()];
        for (const Ring* w : rings)
          for (const Point2& v : *w) {
            INFO("vertex (" << to_string(v.x) << ", " << to_string(v.y) << ")");
            CHECK_FALSE((v != a && v != c && orientation(a, c, v) == 0 && std::min(a.x, c.x) <= v.x &&
                         v.x <= std::max(a.x, c.x) && std::min(a.y, c.y) <= v.y && v.y <= std::max(a.y, c.y)));
          }
      }
  }
  CHECK(contains_point(h, P("-2", "-1.5")));
  CHECK(same_region(h, detail::ifp_hull_reference(s, b)));
}

// Regressions (issue #14, fresh seeds 3888989406 and 4222776219): the NFP of the sheet's complement
// joined its two Minkowski sums with CGAL::join over a range (polyline traits), which segfaulted on
// the first input and lost part of the closure on the second (ifp threw "internal: vertex (-4, -6)
// of the result does not place the part inside the sheet"). Both sums are valid polygons; the join
// is now booleans.hpp's union. Oracle: contains(S, B+t) on a 1/8 grid covering the translations.
TEST_CASE("ifp of a sheet with a hole and a part with a hole: the complement's sums join exactly", "[ifp]") {
  const Ring diamond{P("-2", "-2.25"), P("-2.25", "-2"), P("-2", "-1.75"), P("-1.75", "-2")};  // S's hole
  {  // seed 3888989406 (segfault)
    const Polygon s = poly({P(-1, -2), P(2, 0), P(0, 0), P(0, 2), P(-2, 0), P(-3, 0), P(-3, -1), P(-4, -1), P(-3, -2),
                            P(-4, -3), P(-4, -4), P(-4, -6), P(-2, -4), P(0, -6), P(-1, -3), P(2, -4)},
                           {diamond});
    const Polygon b = poly({P("-1.5", "-2"), P("-1", "-1.5"), P("-1.5", "-1.5"), P("-1.5", "-1"), P("-2", "-1.5"),
                            P("-2.5", "-1"), P("-2.5", "-1.5"), P("-3", "-1.5"), P("-2.5", "-2"), P("-3", "-2.5"),
                            P("-2.5", "-2.5"), P("-2.5", "-3"), P("-2", "-2.5"), P("-1.5", "-3"), P("-1.5", "-2.5"),
                            P("-1", "-2.5")},
                           {{P("-2", "-2.125"), P("-2.125", "-2"), P("-2", "-1.875"), P("-1.875", "-2")}});
    const Region r = ifp(s, b);
    CHECK(grid_check(r, s, b, -3, 3, 8) > 0);
  }
  {  // seed 4222776219 (wrong closure)
    const Polygon s = poly({P(-2, -4), P(0, -2), P(-6, 0), P(-5, -4), P(-6, -6), P(-5, -6), P(-2, -8), P(0, -6)},
                           {{P("-4", "-4.25"), P("-4.25", "-4"), P("-4", "-3.75"), P("-3.75", "-4")}});
    const Polygon b = poly({P(0, -1), P("-1.5", "-1.5"), P(-3, -1), P(-3, -2), P("-3", "-2.5"), P("-2", "-2.5"),
                            P("-1.5", "-3"), P("-1.5", "-2.5")},
                           {{P("-2", "-2.125"), P("-2.125", "-2"), P("-2", "-1.875"), P("-1.875", "-2")}});
    const Region r = ifp(s, b);
    CHECK(grid_check(r, s, b, -6, 2, 8) > 0);
  }
}
