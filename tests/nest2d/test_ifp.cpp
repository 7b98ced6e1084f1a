// IFP kernel (§1.3, issue #2 kernel 2): exact erosion with lower-dimensional parts, and the
// hull-vertex approximation (not a subset of the IFP on concave sheets).
#include <catch2/catch.hpp>

#include <fstream>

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

}  // namespace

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
TEST_CASE("ifp_hull on the input that crashed classify_arrangement", "[ifp]") {
  const Json doc = read_json_file(fixture("nest2d/ifp_hull_classify_crash.json"));
  const Polygon s = read_shape(doc.at("sheet"), NumberModel::decimal, std::nullopt, "sheet");
  const Polygon b = read_shape(doc.at("moving"), NumberModel::decimal, std::nullopt, "moving");
  const Region h = ifp_hull(s, b), r = ifp(s, b);
  // every probe: in the hull IFP iff all hull vertices land in S; the true IFP iff B+p ⊆ S
  for (const Polygon& f : h.faces)
    for (const Point2& v : f.outer) {
      CHECK(contains_point(h, v));
      CHECK(contains_point(r, v) == contains(s, translated(b, v)));
    }
  for (const Polygon& f : r.faces)
    for (const Point2& v : f.outer) CHECK(contains(s, translated(b, v)));
  CHECK(same_region(h, detail::ifp_hull_reference(s, b)));
}
