// Regularized Booleans and exact arrangement classification (§1.4 building blocks).
#include <catch2/catch.hpp>

#include "packoracle/arrangement.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

TEST_CASE("intersection area is exact", "[booleans]") {
  CHECK(intersection_area(rect(0, 0, 2, 2), rect(1, 1, 3, 3)) == 1);
  CHECK(intersection_area(rect(0, 0, 2, 2), rect(2, 0, 3, 2)) == 0);  // touching: zero area
  const Polygon sliver = make_polygon({P("1.999999999", "0"), P("3", "0"), P("3", "2"), P("1.999999999", "2")}, {});
  CHECK(to_string(intersection_area(rect(0, 0, 2, 2), sliver)) == "1/500000000");
  const Polygon frame = shape_from_json(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[3,1],[3,3],[1,3]]]})");
  CHECK(intersection_area(frame, rect(0, 0, 4, 4)) == 12);
  CHECK(intersection_area(frame, rect(1, 1, 3, 3)) == 0);
}

TEST_CASE("union and difference keep exact areas", "[booleans]") {
  const std::vector<Polygon> parts{rect(0, 0, 2, 2), rect(1, 1, 3, 3), rect(5, 5, 6, 6)};
  CHECK(union_area(parts) == 8);
  CHECK(total_area(parts) == 9);
  const auto u = union_of(parts);
  CHECK(u.size() == 2);
  const auto d = difference({rect(0, 0, 4, 4)}, {rect(1, 1, 3, 3)});
  REQUIRE(d.size() == 1);
  CHECK(d[0].holes.size() == 1);
  CHECK(area(d[0]) == 12);
  CHECK(difference({rect(0, 0, 1, 1)}, {rect(0, 0, 1, 1)}).empty());
}

// Every result ring is simple (booleans.hpp): by hand, a 4×4 square minus two 2×2 corner squares
// meeting at (2,2) leaves two squares pinched at (2,2); a frame whose two holes touch at (2,2)
// keeps two holes. Each result must pass make_polygon, and the vertex (2,2) appears once per ring.
TEST_CASE("Boolean results have simple rings: pinched parts are separate polygons", "[booleans]") {
  auto visits = [](const Ring& r, const Point2& p) { return std::count(r.begin(), r.end(), p); };
  const auto pinched = difference({rect(0, 0, 4, 4)}, {rect(2, 0, 4, 2), rect(0, 2, 2, 4)});
  REQUIRE(pinched.size() == 2);
  for (const Polygon& q : pinched) {
    CHECK(area(q) == 4);
    CHECK(q.holes.empty());
    CHECK(visits(q.outer, P(2, 2)) == 1);
    CHECK_NOTHROW(make_polygon(q.outer, q.holes));
  }
  const auto frame = difference({rect(0, 0, 4, 4)}, {rect(1, 1, 2, 2), rect(2, 2, 3, 3)});
  REQUIRE(frame.size() == 1);
  CHECK(area(frame[0]) == 14);
  REQUIRE(frame[0].holes.size() == 2);
  for (const Ring& h : frame[0].holes) CHECK(visits(h, P(2, 2)) == 1);
}

TEST_CASE("classify_arrangement keeps faces, segments and points", "[arrangement]") {
  const Polygon a = rect(0, 0, 1, 1), b = rect(1, 0, 2, 1);
  std::vector<Segment2> segs;
  append_boundary_segments(a, segs);
  append_boundary_segments(b, segs);
  SECTION("two faces sharing an edge are merged") {
    ArrangementStats st;
    Region r = classify_arrangement(segs, [&](const Point2& p) {
      return locate(p, a) != Location::outside || locate(p, b) != Location::outside;
    }, &st);
    REQUIRE(r.faces.size() == 1);
    CHECK(area(r.faces[0]) == 2);
    CHECK(r.edges.empty());
    CHECK(r.points.empty());
    CHECK(st.faces == 3);
  }
  SECTION("the shared edge alone is an isolated segment") {
    Region r = classify_arrangement(segs, [&](const Point2& p) { return locate(p, a) == Location::boundary &&
                                                                       locate(p, b) == Location::boundary; });
    CHECK(r.faces.empty());
    REQUIRE(r.edges.size() == 1);
    CHECK(r.edges[0].a == P(1, 0));
    CHECK(r.edges[0].b == P(1, 1));
    CHECK(r.points.empty());
  }
  SECTION("a single vertex") {
    Region r = classify_arrangement(segs, [&](const Point2& p) { return p == P(1, 1); });
    CHECK(r.faces.empty());
    CHECK(r.edges.empty());
    REQUIRE(r.points.size() == 1);
    CHECK(r.points[0] == P(1, 1));
  }
  SECTION("face plus a dangling collinear chain is merged into one segment") {
    std::vector<Segment2> s2 = segs;
    s2.push_back({P(2, 0), P(3, 0)});
    s2.push_back({P(3, 0), P(4, 0)});
    Region r = classify_arrangement(s2, [&](const Point2& p) {
      return locate(p, a) != Location::outside || (p.y == 0 && p.x >= 2 && p.x <= 4);
    });
    REQUIRE(r.faces.size() == 1);
    CHECK(area(r.faces[0]) == 1);
    REQUIRE(r.edges.size() == 1);
    CHECK(r.edges[0].a == P(2, 0));
    CHECK(r.edges[0].b == P(4, 0));
  }
  SECTION("a frame face has a hole") {
    std::vector<Segment2> s3;
    const Polygon frame = shape_from_json(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[3,1],[3,3],[1,3]]]})");
    append_boundary_segments(frame, s3);
    Region r = classify_arrangement(s3, [&](const Point2& p) { return locate(p, frame) != Location::outside; });
    REQUIRE(r.faces.size() == 1);
    CHECK(r.faces[0].holes.size() == 1);
    CHECK(area(r.faces[0]) == 12);
    CHECK(contains_point(r, P(2, 1)));
    CHECK_FALSE(contains_point(r, P(2, 2)));
  }
}
