// Shape model and validation (§1.1, issue #2 "Bad input"): each error has its code and message.
#include <catch2/catch.hpp>

#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

static Error error_of(const std::string& json, std::optional<long> item = 3) {
  try {
    read_shape(parse_json_exact(json, "t"), NumberModel::decimal, item, "shape");
  } catch (const Error& e) {
    return e;
  }
  FAIL("shape was accepted: " << json);
  throw;
}

TEST_CASE("orientation is normalised, closing duplicate accepted", "[shape]") {
  const Polygon p = shape_from_json(R"({"outer": [[0,0],[0,4],[4,4],[4,0],[0,0]], "holes": [[[1,1],[3,1],[3,3],[1,3]]]})");
  CHECK(p.outer.size() == 4);
  CHECK(twice_signed_area(p.outer) == 32);   // CCW now
  CHECK(twice_signed_area(p.holes[0]) == -8);  // CW now
  CHECK(area(p) == 12);
}

TEST_CASE("validation errors name the item and vertex", "[shape]") {
  {
    Error e = error_of(R"({"outer": [[0,0],[1,1],[0,0]]})");
    CHECK(e.code() == ErrorCode::too_few_vertices);
    CHECK(*e.item() == 3);
    CHECK(e.message() == "outer ring has 2 distinct vertices (at least 3 needed)");
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[1,0],[2,0]]})");
    CHECK(e.code() == ErrorCode::zero_area);
    CHECK(e.message() == "outer ring encloses zero area");
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[3,0],[0,3],[4,4]]})");
    CHECK(e.code() == ErrorCode::self_intersection);
    CHECK(*e.vertex() == 1);
    CHECK(e.message() == "outer ring: edge 1 (3, 0)-(0, 3) meets edge 3 (4, 4)-(0, 0)");
  }
  {  // a spike that folds back on itself
    Error e = error_of(R"({"outer": [[0,0],[4,0],[4,4],[4,2],[0,4]]})");
    CHECK(e.code() == ErrorCode::self_intersection);
  }
  {  // a vertex touching another edge (pinch) is a self-intersection
    Error e = error_of(R"({"outer": [[0,0],[4,0],[2,2],[4,4],[0,4],[2,2]]})");
    CHECK(e.code() == ErrorCode::self_intersection);
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[5,5],[6,5],[6,6]]]})");
    CHECK(e.code() == ErrorCode::hole_outside);
    CHECK(e.message() == "hole 0 lies outside the outer ring");
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[3,1],[5,1],[5,2]]]})");
    CHECK(e.code() == ErrorCode::hole_crossing);
    CHECK(e.message() == "hole 0 touches or crosses the outer ring");
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[9,0],[9,9],[0,9]], "holes": [[[1,1],[5,1],[5,5],[1,5]], [[2,2],[3,2],[3,3]]]})");
    CHECK(e.code() == ErrorCode::hole_crossing);
    CHECK(e.message() == "hole 1 overlaps hole 0");
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[1,0],[0,1]], "colour": 1})");
    CHECK(e.code() == ErrorCode::unknown_key);
  }
  {
    Error e = error_of(R"({"outer": [[0,0],[1,0],["NaN",1]]})");
    CHECK(e.code() == ErrorCode::bad_number);
    CHECK(*e.vertex() == 2);
  }
  {
    Error e = error_of(R"({"holes": []})");
    CHECK(e.code() == ErrorCode::missing_key);
  }
}

TEST_CASE("quarter-turn and rational rotations are exact", "[shape]") {
  const Polygon r = rect(0, 0, 2, 1);
  const Polygon q = rotated_quarter_turns(r, 1);
  CHECK(q.outer[1] == P(0, 2));
  CHECK(area(q) == 2);
  // (3/5, 4/5) is an exact rotation
  const Polygon t = rotated(r, Q("3/5"), Q("4/5"));
  CHECK(area(t) == 2);
  CHECK(t.outer[1] == P("6/5", "8/5"));
}

TEST_CASE("point location", "[predicates]") {
  const Polygon p = shape_from_json(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[3,1],[3,3],[1,3]]]})");
  CHECK(locate(P(0, 0), p) == Location::boundary);
  CHECK(locate(P("0.5", "2"), p) == Location::inside);
  CHECK(locate(P(2, 2), p) == Location::outside);
  CHECK(locate(P(1, 2), p) == Location::boundary);
  CHECK(locate(P(5, 2), p) == Location::outside);
}

TEST_CASE("interiors_overlap, touch and clearance are distinct", "[predicates]") {
  const Polygon a = rect(0, 0, 2, 2);
  // edge contact: touch, no overlap
  CHECK_FALSE(interiors_overlap(a, rect(2, 0, 4, 2)));
  CHECK(touch(a, rect(2, 0, 4, 2)));
  CHECK(clearance2(a, rect(2, 0, 4, 2)) == 0);
  // corner contact
  CHECK(touch(a, rect(2, 2, 3, 3)));
  // separated by 1 in x and 1 in y: squared distance 2
  CHECK_FALSE(touch(a, rect(3, 3, 4, 4)));
  CHECK(clearance2(a, rect(3, 3, 4, 4)) == 2);
  // identical squares overlap (same-side shared edges, no crossing)
  auto w = interiors_overlap(a, a);
  REQUIRE(w);
  CHECK(locate(*w, a) == Location::inside);
  // proper crossing
  w = interiors_overlap(a, rect(1, 1, 3, 3));
  REQUIRE(w);
  CHECK(locate(*w, rect(1, 1, 3, 3)) == Location::inside);
  CHECK(locate(*w, a) == Location::inside);
  // one inside the other without boundary contact
  CHECK(interiors_overlap(rect(0, 0, 10, 10), rect(4, 4, 5, 5)));
  // part in a hole of exactly its size: touching, not overlapping
  const Polygon frame = shape_from_json(R"({"outer": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[3,1],[3,3],[1,3]]]})");
  CHECK_FALSE(interiors_overlap(frame, rect(1, 1, 3, 3)));
  CHECK(touch(frame, rect(1, 1, 3, 3)));
  // vertex on edge
  const Polygon tri = make_polygon({P(1, 2), P(2, 3), P(0, 3)}, {});
  CHECK(touch(a, tri));
  CHECK_FALSE(interiors_overlap(a, tri));
  // 1e-9 overlap is found exactly
  const Polygon sliver = make_polygon({P("1.999999999", "0"), P("3", "0"), P("3", "2"), P("1.999999999", "2")}, {});
  CHECK(interiors_overlap(a, sliver));
}

TEST_CASE("containment", "[predicates]") {
  const Polygon sheet = shape_from_json(R"({"outer": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[4,4],[6,4],[6,6],[4,6]]]})");
  CHECK(contains(sheet, rect(0, 0, 4, 10)));
  CHECK_FALSE(contains(sheet, rect(3, 3, 7, 7)));   // covers the hole
  CHECK_FALSE(contains(sheet, rect(5, 0, 7, 5)));   // crosses into the hole
  CHECK_FALSE(contains(sheet, rect(9, 9, 11, 11))); // sticks out
  CHECK(contains(rect(0, 0, 2, 2), rect(0, 0, 2, 2)));
}
