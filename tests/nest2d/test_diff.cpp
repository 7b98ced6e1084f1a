// `diff nfp` / `diff ifp` (issue #8 item 5): hand-derived answers. Oracles: the sets are derived by
// hand in the comments; witnesses are re-checked with point location / Boolean areas here.
#include <catch2/catch.hpp>

#include "packoracle/booleans.hpp"
#include "packoracle/diff2d.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;
using namespace packoracle::diff2d;

namespace {

Polygon poly(Ring outer, std::vector<Ring> holes = {}) { return make_polygon(std::move(outer), std::move(holes)); }
Polygon box(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1) {
  return poly({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}
bool same_faces(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  return difference(a, b).empty() && difference(b, a).empty();
}
// the witness of a false-free NFP part: A and B+w share an interior point (point location only)
void check_overlap_witness(const Polygon& a, const Polygon& b, const DiffPart& p) {
  REQUIRE(p.witness);
  REQUIRE(p.evidence);
  CHECK(locate(*p.evidence, a) == Location::inside);
  CHECK(locate(*p.evidence, translated(b, *p.witness)) == Location::inside);
}

}  // namespace

TEST_CASE("diff nfp: the exact NFP against itself is equal", "[diff]") {
  const Polygon a = poly({P(0, 0), P(3, 0), P(3, 3), P(2, 3), P(2, 1), P(1, 1), P(1, 3), P(0, 3)});
  const Polygon b = rect(0, 0, 1, 1);
  const DiffResult r = diff_nfp(a, b, candidate_of(nfp(a, b)));
  CHECK(r.equal);
  CHECK(r.false_free.region.empty());
  CHECK(r.false_blocked.region.empty());
  CHECK(r.lost_edges.empty());
  CHECK(r.lost_points.empty());
  CHECK_FALSE(r.false_free.witness);
}

TEST_CASE("diff nfp: a candidate without the slot's crack loses the edge (1,1)-(1,3)", "[diff]") {
  // U = [0,3]² minus the slot [1,2]×[1,3], B = unit square: closure [-1,3]², crack {1}×[1,3]
  // (docs/nfp_ifp.md). A packer with the closure only forbids the crack: false-blocked = that edge.
  const Polygon a = poly({P(0, 0), P(3, 0), P(3, 3), P(2, 3), P(2, 1), P(1, 1), P(1, 3), P(0, 3)});
  const Polygon b = rect(0, 0, 1, 1);
  Candidate c;
  c.faces = {rect(-1, -1, 3, 3)};
  const DiffResult r = diff_nfp(a, b, c);
  CHECK_FALSE(r.equal);
  CHECK(r.false_free.region.empty());
  CHECK(r.false_blocked.region.faces.empty());
  REQUIRE(r.false_blocked.region.edges.size() == 1);
  CHECK(r.false_blocked.region.edges[0].a == P(1, 1));
  CHECK(r.false_blocked.region.edges[0].b == P(1, 3));
  CHECK(r.false_blocked.area == 0);
  REQUIRE(r.lost_edges.size() == 1);
  CHECK(r.lost_edges[0].a == P(1, 1));
  CHECK(r.lost_edges[0].b == P(1, 3));
  CHECK(r.lost_points.empty());
  REQUIRE(r.false_blocked.witness);
  const Point2 w = *r.false_blocked.witness;
  CHECK(w.x == 1);
  CHECK((w.y >= 1 && w.y <= 3));
  CHECK(intersection_area(a, translated(b, w)) == 0);  // feasible: they only touch
  // the regularized symmetric difference sees nothing
  CHECK(difference(c.faces, nfp(a, b).closure).empty());
  CHECK(difference(nfp(a, b).closure, c.faces).empty());
}

TEST_CASE("diff nfp: a pocket candidate without the crack point loses the point (1,1)", "[diff]") {
  const Polygon a = poly({P(0, 0), P(3, 0), P(3, 3), P(0, 3)}, {{P(1, 1), P(1, 2), P(2, 2), P(2, 1)}});
  const Polygon b = rect(0, 0, 1, 1);
  Candidate c;
  c.faces = {rect(-1, -1, 3, 3)};
  const DiffResult r = diff_nfp(a, b, c);
  CHECK_FALSE(r.equal);
  CHECK(r.false_blocked.region.edges.empty());
  REQUIRE(r.false_blocked.region.points.size() == 1);
  CHECK(r.false_blocked.region.points[0] == P(1, 1));
  REQUIRE(r.lost_points.size() == 1);
  CHECK(r.lost_points[0] == P(1, 1));
  CHECK(r.false_blocked.witness == P(1, 1));
}

TEST_CASE("diff nfp: a candidate shrunk by e has false-free area 8e - 4e^2", "[diff]") {
  // A = B = unit square: exact closure [-1,1]²; candidate [-1+e, 1-e]²: the frame of width e
  // is allowed but overlapping: area 4 - (2-2e)² = 8e - 4e².
  const Polygon a = rect(0, 0, 1, 1), b = rect(0, 0, 1, 1);
  for (const char* es : {"1/10", "1e-30", "1/1152921504606846976"}) {
    INFO("e = " << es);
    const Rational e = Q(es);
    Candidate c;
    c.faces = {box(-1 + e, -1 + e, 1 - e, 1 - e)};
    const DiffResult r = diff_nfp(a, b, c);
    CHECK_FALSE(r.equal);
    CHECK(r.false_free.area == 8 * e - 4 * e * e);
    CHECK(same_faces(r.false_free.region.faces, difference({box(-1, -1, 1, 1)}, c.faces)));
    CHECK(r.false_free.region.edges.empty());
    CHECK(r.false_blocked.region.empty());
    check_overlap_witness(a, b, r.false_free);
    CHECK(locate(*r.false_free.witness, c.faces[0]) != Location::inside);
  }
  SECTION("e = 1/10: area 19/25 exactly") {
    Candidate c;
    c.faces = {box(Q("-0.9"), Q("-0.9"), Q("0.9"), Q("0.9"))};
    CHECK(diff_nfp(a, b, c).false_free.area == Q("19/25"));
  }
}

TEST_CASE("diff nfp: a candidate split into two halves leaves the seam false-free (a segment)", "[diff]") {
  // Candidate {[-1,0]×[-1,1], [0,1]×[-1,1]}: the packer forbids the union of the OPEN halves, so the
  // seam {0}×(-1,1) is allowed although every point of it overlaps: false-free = that segment.
  const Polygon a = rect(0, 0, 1, 1), b = rect(0, 0, 1, 1);
  Candidate c;
  c.faces = {rect(-1, -1, 0, 1), rect(0, -1, 1, 1)};
  const DiffResult r = diff_nfp(a, b, c);
  CHECK_FALSE(r.equal);
  CHECK(r.false_free.area == 0);
  CHECK(r.false_free.region.faces.empty());
  REQUIRE(r.false_free.region.edges.size() == 1);
  CHECK(r.false_free.region.edges[0].a == P(0, -1));
  CHECK(r.false_free.region.edges[0].b == P(0, 1));
  check_overlap_witness(a, b, r.false_free);
  CHECK(r.false_blocked.region.empty());
}

TEST_CASE("diff nfp --closed: the exact closure forbids the touching placements on its boundary", "[diff]") {
  const Polygon a = rect(0, 0, 1, 1), b = rect(0, 0, 1, 1);
  Candidate c;
  c.faces = {rect(-1, -1, 1, 1)};
  const DiffResult open = diff_nfp(a, b, c, Interpretation::open);
  CHECK(open.equal);
  const DiffResult closed = diff_nfp(a, b, c, Interpretation::closed);
  CHECK_FALSE(closed.equal);
  CHECK(closed.false_free.region.empty());
  CHECK(closed.false_blocked.area == 0);
  CHECK(closed.false_blocked.region.faces.empty());
  // the boundary of [-1,1]² as four maximal segments
  REQUIRE(closed.false_blocked.region.edges.size() == 4);
  Rational len = 0;
  for (const Segment2& s : closed.false_blocked.region.edges) {
    len += abs(s.b.x - s.a.x) + abs(s.b.y - s.a.y);
    CHECK((abs(s.a.x) == 1 || abs(s.a.y) == 1));
  }
  CHECK(len == 8);
  const Point2 w = *closed.false_blocked.witness;
  CHECK(intersection_area(a, translated(b, w)) == 0);
  CHECK(locate(w, c.faces[0]) == Location::boundary);
}

TEST_CASE("diff nfp: a candidate too large has the exact false-blocked area", "[diff]") {
  const Polygon a = rect(0, 0, 2, 1), b = rect(0, 0, 1, 1);  // closure [-1,2]×[-1,1]
  Candidate c;
  c.faces = {rect(-1, -1, 3, 1)};  // forbids (2,3)×(-1,1): feasible placements, area 2
  const DiffResult r = diff_nfp(a, b, c);
  CHECK(r.false_free.region.empty());
  CHECK(r.false_blocked.area == 2);
  CHECK(same_faces(r.false_blocked.region.faces, {rect(2, -1, 3, 1)}));
  const Point2 w = *r.false_blocked.witness;
  CHECK(w.x > 2);
  CHECK(intersection_area(a, translated(b, w)) == 0);
}

TEST_CASE("diff ifp: the hull-vertex IFP on an L sheet adds the false-free pentagon of area 14", "[diff][ifp]") {
  // S = [0,10]×[0,4] ∪ [0,4]×[0,10] (notch corner (4,4)), B = triangle (0,0),(6,0),(0,6).
  // Hull vertices in S ⟺ t ∈ [0,4]² (t+(6,0) needs ty ≤ 4, t+(0,6) needs tx ≤ 4), so the hull IFP is
  // [0,4]². B+t avoids the notch (x>4, y>4) ⟺ tx+ty+6 ≤ 8, so IFP = {t ≥ 0, tx+ty ≤ 2}.
  // False-free = {t ∈ [0,4]², tx+ty > 2}: closure the pentagon (2,0),(4,0),(4,4),(0,4),(0,2), area 14.
  const Polygon s = poly({P(0, 0), P(10, 0), P(10, 4), P(4, 4), P(4, 10), P(0, 10)});
  const Polygon b = poly({P(0, 0), P(6, 0), P(0, 6)});
  const Region hull = ifp_hull(s, b);
  REQUIRE(same_faces(hull.faces, {rect(0, 0, 4, 4)}));
  const DiffResult r = diff_ifp(s, b, candidate_of(hull));
  CHECK_FALSE(r.equal);
  CHECK(r.false_free.area == 14);
  CHECK(same_faces(r.false_free.region.faces, {poly({P(2, 0), P(4, 0), P(4, 4), P(0, 4), P(0, 2)})}));
  CHECK(r.false_free.region.edges.empty());
  CHECK(r.false_blocked.region.empty());
  REQUIRE(r.false_free.witness);
  const Point2 w = *r.false_free.witness;
  CHECK(w.x + w.y > 2);  // in the set, not only in its closure
  CHECK_FALSE(contains(s, translated(b, w)));
  REQUIRE(r.false_free.evidence);
  CHECK(locate(*r.false_free.evidence, s) == Location::outside);
  CHECK(locate(*r.false_free.evidence, translated(b, w)) == Location::inside);
  // the exact IFP against itself
  CHECK(diff_ifp(s, b, candidate_of(ifp(s, b))).equal);
}

TEST_CASE("diff ifp: a box IFP without the corridor segments loses them", "[diff][ifp]") {
  // U sheet [0,7]×[0,2] ∪ [0,2]×[0,5] ∪ [5,7]×[0,5], B = [0,2]×[0,1]: IFP = [0,5]×[0,1] plus the
  // segments {0}×[1,4] and {5}×[1,4] (test_ifp.cpp). A candidate with the face only loses both.
  const Polygon s = poly({P(0, 0), P(7, 0), P(7, 5), P(5, 5), P(5, 2), P(2, 2), P(2, 5), P(0, 5)});
  const Polygon b = rect(0, 0, 2, 1);
  Candidate c;
  c.faces = {rect(0, 0, 5, 1)};
  const DiffResult r = diff_ifp(s, b, c);
  CHECK_FALSE(r.equal);
  CHECK(r.false_free.region.empty());
  REQUIRE(r.false_blocked.region.edges.size() == 2);
  CHECK(r.false_blocked.region.edges[0].a == P(0, 1));
  CHECK(r.false_blocked.region.edges[0].b == P(0, 4));
  CHECK(r.false_blocked.region.edges[1].a == P(5, 1));
  CHECK(r.false_blocked.region.edges[1].b == P(5, 4));
  CHECK(r.lost_edges.size() == 2);
  const Point2 w = *r.false_blocked.witness;
  CHECK(contains(s, translated(b, w)));
  CHECK(w.y > 1);
}

TEST_CASE("outside_neighbourhood: a region within the tol-box of the boundary, and one beyond", "[diff]") {
  const std::vector<Segment2> boundary{{P(0, 0), P(10, 0)}};
  Region near;
  near.faces = {box(1, 0, 9, Q("0.005"))};
  CHECK_FALSE(outside_neighbourhood(near, boundary, Q("0.005")));
  Region far;
  far.faces = {box(1, 0, 9, Q("0.006"))};
  const auto w = outside_neighbourhood(far, boundary, Q("0.005"));
  REQUIRE(w);
  CHECK(w->y > Q("0.005"));
  Region seg;
  seg.edges = {Segment2{Point2{Rational(-1), Q("0.004")}, Point2{Rational(11), Q("0.004")}}};  // sticks out beyond x = 10.005
  const auto v = outside_neighbourhood(seg, boundary, Q("0.005"));
  REQUIRE(v);
  CHECK((v->x > Q("10.005") || v->x < Q("-0.005")));
}

TEST_CASE("diff layout: 2nd part off the bottom-left point, 3rd overlapping (hand-derived)", "[diff][layout]") {
  // Sheet [0,10]², unit squares at (0,0), (3,2), (7/2,2). Step 1: F = [0,9]² minus the open
  // (−1,1)², p* = (1,0), displacement (2,2), in a face. Step 2 overlaps part 1 in [7/2,4]×[2,3]
  // (area 1/2); the nearest point of F is 1/2 away (the right wall of (2,4)×(1,3)): distance² 1/4.
  // The exact rule on the same sequence places them at (0,0), (1,0), (2,0): U = 3/100.
  const Polygon sheet = rect(0, 0, 10, 10);
  const Polygon sq = rect(0, 0, 1, 1);
  const std::vector<Polygon> placed{sq, translated(sq, P(3, 2)), translated(sq, P("3.5", "2"))};
  const LayoutDiff d = diff_layout(sheet, placed);
  REQUIRE(d.steps.size() == 3);
  CHECK(d.steps[0].in_feasible);
  CHECK(d.steps[0].is_bottom_left);
  CHECK(d.steps[1].in_feasible);
  CHECK(d.steps[1].position_dimension == 2);
  CHECK_FALSE(d.steps[1].is_bottom_left);
  CHECK(d.steps[1].bottom_left == P(1, 0));
  CHECK(d.steps[1].bottom_left_dimension == 2);
  CHECK(d.steps[1].displacement == P(2, 2));
  CHECK_FALSE(d.steps[2].in_feasible);
  CHECK_FALSE(d.steps[2].outside_sheet);
  CHECK(d.steps[2].overlaps == std::vector<size_t>{1});
  CHECK(d.steps[2].overlap_area == Q("1/2"));
  REQUIRE(d.steps[2].distance2);
  CHECK(*d.steps[2].distance2 == Q("1/4"));
  CHECK(d.steps[2].bottom_left == P(1, 0));
  CHECK(d.steps_outside_f == 1);
  CHECK(d.steps_not_bottom_left == 2);
  REQUIRE(d.exact_positions.size() == 3);
  CHECK(d.exact_positions[2] == P(2, 0));
  CHECK(d.exact_placed_area / d.sheet_area == Q("3/100"));
}

TEST_CASE("diff layout: an exact-width slot position is in F (dimension 1)", "[diff][layout]") {
  // sheet [0,3]×[0,2]; part 1 = [0,1]×[0,2], part 2 = [2,3]×[0,2]; part 3 = [1,2]×[0,1] fits the slot
  // of exactly its width: F_3 = the segment {1}×[0,1], p* = (1,0), dimension 1.
  const Polygon sheet = rect(0, 0, 3, 2);
  const std::vector<Polygon> placed{rect(0, 0, 1, 2), rect(2, 0, 3, 2), rect(1, 1, 2, 2)};
  const LayoutDiff d = diff_layout(sheet, placed);
  CHECK(d.steps[2].in_feasible);
  CHECK(d.steps[2].position_dimension == 1);
  CHECK(d.steps[2].bottom_left == P(1, 0));
  CHECK(d.steps[2].bottom_left_dimension == 1);
  CHECK(d.steps[2].displacement == P(0, 1));
}
