// NFP kernel (§1.2, issue #2 kernel 1): exact closures and cracks on degenerate families, checked
// against hand-derived values AND the independent arrangement reference (nfp_reference).
#include <catch2/catch.hpp>

#include <fstream>

#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/nest_internal.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

Polygon poly(Ring outer, std::vector<Ring> holes = {}) { return make_polygon(std::move(outer), std::move(holes)); }

// U shape: [0,3]² minus the slot [1,2]×[1,3] (open at the top); scaled by s
Polygon slot_part(const Rational& s) {
  return poly({{0 * s, 0 * s}, {3 * s, 0 * s}, {3 * s, 3 * s}, {2 * s, 3 * s}, {2 * s, 1 * s}, {1 * s, 1 * s}, {1 * s, 3 * s}, {0 * s, 3 * s}});
}
Polygon square(const Rational& x0, const Rational& y0, const Rational& s) {
  return poly({{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}});
}

std::string seg_text(const Segment2& s) {
  return "(" + to_string(s.a.x) + "," + to_string(s.a.y) + ")-(" + to_string(s.b.x) + "," + to_string(s.b.y) + ")";
}

bool same_closure(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  return difference(a, b).empty() && difference(b, a).empty();
}

// fast == reference, exactly (closures by symmetric difference, cracks as normalized lists)
void check_against_reference(const Polygon& a, const Polygon& b) {
  const Nfp f = nfp(a, b);
  const Nfp r = nfp_reference(a, b);
  CHECK(same_closure(f.closure, r.closure));
  REQUIRE(f.crack_edges.size() == r.crack_edges.size());
  for (size_t i = 0; i < f.crack_edges.size(); ++i) {
    INFO("fast " << seg_text(f.crack_edges[i]) << " reference " << seg_text(r.crack_edges[i]));
    CHECK(f.crack_edges[i].a == r.crack_edges[i].a);
    CHECK(f.crack_edges[i].b == r.crack_edges[i].b);
  }
  CHECK(f.crack_points == r.crack_points);
}

// in_overlap_locus agrees with both direct methods
void check_point(const Nfp& n, const Polygon& a, const Polygon& b, const Point2& p, bool expected) {
  INFO("p = (" << to_string(p.x) << ", " << to_string(p.y) << ")");
  CHECK(in_overlap_locus(n, p) == expected);
  CHECK(interiors_overlap(a, translated(b, p)).has_value() == expected);
  CHECK((intersection_area(a, translated(b, p)) > 0) == expected);
}

}  // namespace

TEST_CASE("nfp of two unit squares: closure [-1,1]^2, no cracks", "[nfp]") {
  const Polygon a = rect(0, 0, 1, 1), b = rect(0, 0, 1, 1);
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  CHECK(n.closure[0].holes.empty());
  CHECK(n.closure[0].outer.size() == 4);
  CHECK(area(n.closure[0]) == 4);
  CHECK(same_closure(n.closure, {rect(-1, -1, 1, 1)}));
  CHECK(n.crack_edges.empty());
  CHECK(n.crack_points.empty());
  check_point(n, a, b, P(0, 0), true);
  check_point(n, a, b, P(1, 0), false);   // edge contact
  check_point(n, a, b, P(1, 1), false);   // vertex contact
  check_point(n, a, b, P("1/2", "-1"), false);
  check_point(n, a, b, P("1/2", "-99/100"), true);
  check_against_reference(a, b);
}

TEST_CASE("slot of exact width: crack segment with exact endpoints", "[nfp][degenerate]") {
  for (const char* scale : {"1", "0.1", "1e-9", "1e9"}) {
    INFO("scale " << scale);
    const Rational s = Q(scale);
    const Polygon a = slot_part(s), b = square(0, 0, s);
    const Nfp n = nfp(a, b);
    REQUIRE(n.closure.size() == 1);
    CHECK(n.closure[0].holes.empty());
    CHECK(same_closure(n.closure, {poly({{-s, -s}, {3 * s, -s}, {3 * s, 3 * s}, {-s, 3 * s}})}));
    REQUIRE(n.crack_edges.size() == 1);
    CHECK(n.crack_edges[0].a == Point2{s, s});
    CHECK(n.crack_edges[0].b == Point2{s, 3 * s});
    CHECK(n.crack_points.empty());
    check_point(n, a, b, {s, 2 * s}, false);          // sliding in the slot: touches both walls
    check_point(n, a, b, {s, s}, false);              // at the bottom of the slot
    check_point(n, a, b, {s, s / 2}, true);
    check_point(n, a, b, {s + s / 1000, 2 * s}, true);
    check_point(n, a, b, {s, 3 * s}, false);          // on the closure boundary, top of the walls
  }
  check_against_reference(slot_part(1), square(0, 0, 1));
}

TEST_CASE("moving part exactly fills a hole of the fixed part: crack point", "[nfp][degenerate]") {
  const Polygon a = poly({P(0, 0), P(3, 0), P(3, 3), P(0, 3)}, {{P(1, 1), P(1, 2), P(2, 2), P(2, 1)}});
  const Polygon b = rect(0, 0, 1, 1);
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  CHECK(n.closure[0].holes.empty());
  CHECK(same_closure(n.closure, {rect(-1, -1, 3, 3)}));
  CHECK(n.crack_edges.empty());
  REQUIRE(n.crack_points.size() == 1);
  CHECK(n.crack_points[0] == P(1, 1));
  check_point(n, a, b, P(1, 1), false);
  check_point(n, a, b, P("1", "1/1000000"), true);
  check_against_reference(a, b);
}

TEST_CASE("fixed part exactly fills a hole of the moving part: crack point", "[nfp][degenerate]") {
  // B = [-1,2]^2 with hole [0,1]^2; A = [0,1]^2. B+0 has A exactly in its hole.
  const Polygon a = rect(0, 0, 1, 1);
  const Polygon b = poly({P(-1, -1), P(2, -1), P(2, 2), P(-1, 2)}, {{P(0, 0), P(0, 1), P(1, 1), P(1, 0)}});
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  CHECK(same_closure(n.closure, {rect(-2, -2, 2, 2)}));
  CHECK(n.crack_edges.empty());
  REQUIRE(n.crack_points.size() == 1);
  CHECK(n.crack_points[0] == P(0, 0));
  check_point(n, a, b, P(0, 0), false);
  check_point(n, a, b, P("1/3", "0"), true);
  check_against_reference(a, b);
}

TEST_CASE("hole wider than the part: NFP closure keeps a hole, no cracks", "[nfp]") {
  const Polygon a = poly({P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {{P(1, 1), P(1, 3), P(3, 3), P(3, 1)}});
  const Polygon b = rect(0, 0, 1, 1);
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  REQUIRE(n.closure[0].holes.size() == 1);
  CHECK(area(n.closure[0]) == 25 - 1);
  CHECK(n.crack_edges.empty());
  CHECK(n.crack_points.empty());
  check_point(n, a, b, P("3/2", "3/2"), false);   // free inside the hole
  check_point(n, a, b, P(1, 1), false);           // corner of the hole region
  check_point(n, a, b, P("1/2", "3/2"), true);
  check_against_reference(a, b);
}

TEST_CASE("hole exactly as wide as the part in one direction: crack segment inside", "[nfp][degenerate]") {
  // hole [1,2]×[1,4] and B the unit square: B slides vertically in the hole.
  const Polygon a = poly({P(0, 0), P(3, 0), P(3, 5), P(0, 5)}, {{P(1, 1), P(1, 4), P(2, 4), P(2, 1)}});
  const Polygon b = rect(0, 0, 1, 1);
  const Nfp n = nfp(a, b);
  REQUIRE(n.closure.size() == 1);
  CHECK(n.closure[0].holes.empty());
  REQUIRE(n.crack_edges.size() == 1);
  CHECK(n.crack_edges[0].a == P(1, 1));
  CHECK(n.crack_edges[0].b == P(1, 3));
  CHECK(n.crack_points.empty());
  check_point(n, a, b, P(1, 2), false);
  check_point(n, a, b, P(1, 3), false);
  check_point(n, a, b, P("1", "7/2"), true);
  check_against_reference(a, b);
}

TEST_CASE("collinear touching edges and vertex-on-edge contacts", "[nfp][degenerate]") {
  // triangle B against a square A: vertex of B on an edge of A, edge of B along an edge of A
  const Polygon a = rect(0, 0, 2, 2);
  const Polygon b = poly({P(0, 0), P(1, 0), P(0, 1)});
  const Nfp n = nfp(a, b);
  CHECK(n.crack_edges.empty());
  CHECK(n.crack_points.empty());
  check_point(n, a, b, P(2, 0), false);            // B's vertical leg along A's right edge
  check_point(n, a, b, P("2", "1/2"), false);        // ... shifted: collinear partial overlap
  check_point(n, a, b, P("3/2", "2"), false);        // B's bottom edge on A's top edge
  check_point(n, a, b, P(-1, 2), false);           // vertex (0,2) of B+p on A's corner (0,2)
  check_point(n, a, b, P("-1/2", "3/2"), true);
  check_point(n, a, b, P("199/100", "0"), true);
  // apex-down triangle: vertex on an edge, vertex on a corner
  const Polygon v = poly({P(0, 0), P(1, 1), P(-1, 1)});
  const Nfp nv = nfp(a, v);
  CHECK(nv.crack_edges.empty());
  CHECK(nv.crack_points.empty());
  check_point(nv, a, v, P(1, 2), false);           // apex on A's top edge
  check_point(nv, a, v, P("1", "19/10"), true);
  check_point(nv, a, v, P(2, 2), false);           // apex on A's corner
  check_point(nv, a, v, P("2", "19/10"), true);      // apex on A's right edge, arm cuts the corner
  check_point(nv, a, v, P("21/10", "2"), false);
  check_against_reference(a, v);
  check_against_reference(a, b);
}

TEST_CASE("two fixed pieces forming an exact corridor (nfp_of_set)", "[nfp][degenerate]") {
  // two bars [0,5]×[0,1] and [0,5]×[2,3]; the unit square slides between them along y = 1
  const std::vector<Polygon> fixed{rect(0, 0, 5, 1), rect(0, 2, 5, 3)};
  const Polygon b = rect(0, 0, 1, 1);
  const Nfp n = detail::nfp_of_set(fixed, b);
  REQUIRE(n.closure.size() == 1);
  REQUIRE(n.crack_edges.size() == 1);
  CHECK(n.crack_edges[0].a == P(-1, 1));
  CHECK(n.crack_edges[0].b == P(5, 1));
  CHECK(n.crack_points.empty());
  const Nfp r = detail::nfp_of_set_reference(fixed, b);
  CHECK(same_closure(n.closure, r.closure));
  REQUIRE(r.crack_edges.size() == 1);
  CHECK(r.crack_edges[0].a == P(-1, 1));
  CHECK(r.crack_edges[0].b == P(5, 1));
}

TEST_CASE("non-convex parts with holes on both sides match the reference", "[nfp]") {
  const Polygon a = poly({P(0, 0), P(6, 0), P(6, 2), P(4, 2), P(4, 4), P(6, 4), P(6, 6), P(0, 6)},
                         {{P(1, 1), P(1, 3), P(3, 3), P(3, 1)}});
  const Polygon b = poly({P(0, 0), P(2, 0), P(2, 2), P(0, 2)}, {{P("1/2", "1/2"), P("1/2", "3/2"), P("3/2", "3/2"), P("3/2", "1/2")}});
  check_against_reference(a, b);
  const Nfp n = nfp(a, b);
  // B (2×2) exactly fills A's notch [4,6]×[2,4] and A's hole [1,3]^2 (its own hole is empty there)
  CHECK(!in_overlap_locus(n, P(4, 2)));
  CHECK(!in_overlap_locus(n, P(1, 1)));
  CHECK(!interiors_overlap(a, translated(b, P(1, 1))));
}

TEST_CASE("ESICUP shapes0 part pairs with cracks: nfp equals the reference", "[corpus][nfp]") {
  const std::string path = data_root() + "/esicup/instances/spp/shapes0.json";
  std::ifstream probe(path);
  if (!probe) {
    PACKORACLE_SKIP(path << " not found (set PACKORACLE_DATA)");
  }
  const Json doc = read_json_file(path);
  std::vector<Polygon> rot;  // part k at quarter turn q is rot[4k + q]
  for (const Json& it : doc.at("items")) {
    const Polygon p = make_polygon(read_ring(it.at("shape").at("data"), NumberModel::decimal, "item"), {});
    for (int q = 0; q < 4; ++q) rot.push_back(rotated_quarter_turns(p, q));
  }
  REQUIRE(rot.size() == 16);
  // the pairs found with a crack edge by a sweep over all (i, every 3rd j); one without cracks
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{8, 12}, {9, 15}, {11, 12}, {14, 9}, {5, 9}}) {
    INFO("pair " << i << "," << j);
    const Nfp n = nfp(rot[i], rot[j]);
    CHECK(n.crack_edges.size() == (i == 5 ? 0u : 1u));
    CHECK(n.crack_points.empty());
    check_against_reference(rot[i], rot[j]);
    for (const Segment2& s : n.crack_edges) {
      const Point2 m{(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2};
      CHECK_FALSE(interiors_overlap(rot[i], translated(rot[j], m)));
      CHECK(intersection_area(rot[i], translated(rot[j], m)) == 0);
    }
  }
}
