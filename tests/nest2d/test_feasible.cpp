// Closed feasible set and bottom-left point (§1.4–1.5, issue #2): hand-derived exact answers,
// fast path == independent reference, and the cases regularized Booleans lose.
#include <catch2/catch.hpp>

#include "packoracle/error.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "tests/nest2d/test_feasible_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

FeasibleProblem problem(Polygon sheet, std::vector<Polygon> obstacles, Polygon moving, Rational sigma = 0) {
  FeasibleProblem p;
  p.sheet = std::move(sheet);
  p.obstacles = std::move(obstacles);
  p.moving = std::move(moving);
  p.clearance = sigma;
  return p;
}

Region expected(std::vector<Polygon> faces, std::vector<Segment2> edges, std::vector<Point2> points = {}) {
  Region r{std::move(faces), std::move(edges), std::move(points)};
  detail::finish_region(r);
  return r;
}

// Runs both paths, checks each against the expected region and bottom-left point.
void check(const FeasibleProblem& pr, const Region& want, std::optional<Point2> bl, int dim, bool exact = true) {
  const FeasibleResult fast = feasible_set(pr);
  const FeasibleResult ref = feasible_set_reference(pr);
  INFO("fast: " << str(fast.feasible));
  INFO("reference: " << str(ref.feasible));
  INFO("expected: " << str(want));
  CHECK(same_region(fast.feasible, want));
  CHECK(same_region(ref.feasible, want));
  CHECK(str(fast.feasible) == str(ref.feasible));  // the same canonical text, not only the same set
  REQUIRE(fast.bottom_left.has_value() == bl.has_value());
  REQUIRE(ref.bottom_left.has_value() == bl.has_value());
  if (bl) {
    CHECK(str(*fast.bottom_left) == str(*bl));
    CHECK(str(*ref.bottom_left) == str(*bl));
  }
  CHECK(fast.dimension == dim);
  CHECK(ref.dimension == dim);
  CHECK(fast.exact == exact);
  CHECK(ref.exact == exact);
}

const Polygon kB = rect(0, 0, 2, 2);  // the 2×2 moving part of most cases

FeasibleProblem load_problem(const std::string& name) {
  const Json j = read_json_file(fixture("nest2d/" + name));
  FeasibleProblem p;
  p.sheet = read_shape(j.at("sheet"), NumberModel::decimal, std::nullopt, "sheet");
  for (size_t i = 0; i < j.at("obstacles").size(); ++i)
    p.obstacles.push_back(read_shape(j.at("obstacles")[i], NumberModel::decimal, long(i), "obstacles"));
  p.moving = read_shape(j.at("moving"), NumberModel::decimal, std::nullopt, "moving");
  p.clearance = read_number(j.at("clearance"), NumberModel::decimal, "clearance");
  return p;
}

// Diamond fixtures (issue #14 item 4): sheet |x|+|y| ≤ 1+d, part |x|+|y| ≤ 1, σ = 1. Walls and part
// edges are parallel diagonals; the distance from the wall x+y = 1+d to B+p is (d − (px+py))/√2, so
// by hand F_σ = {|px|+|py| ≤ d − √2}: non-empty iff d² ≥ 2 (d > 0). The octagon's support along
// (1,1) is c/√2, c = 1.414214, so F' = {|px|+|py| ≤ d − c} = ∅ whenever d < c.
// p ∈ F_σ by the hand formula, exactly: e = d − |px| − |py| ≥ 0 and e² ≥ 2.
bool in_diamond_f_sigma(const Rational& d, const Point2& p) {
  const Rational e = d - abs(p.x) - abs(p.y);
  return e >= 0 && e * e >= 2;
}

}  // namespace

TEST_CASE("feasible: slot of exactly the part's width is a segment (dimension 1)", "[feasible]") {
  // obstacles [0,4]×[0,6] and [6,10]×[0,6] leave a slot x ∈ [4,6]: B slides on x = 4
  const auto pr = problem(rect(0, 0, 10, 10), {rect(0, 0, 4, 6), rect(6, 0, 10, 6)}, kB);
  check(pr, expected({rect(0, 6, 8, 8)}, {{P(4, 0), P(4, 6)}}), P(4, 0), 1);
  SECTION("regularized Booleans lose the slot") {
    const FeasibleResult reg = detail::feasible_set_regularized(pr);
    CHECK(same_region(reg.feasible, expected({rect(0, 6, 8, 8)}, {})));
    CHECK(str(*reg.bottom_left) == "(0,6)");
    CHECK(reg.dimension == 2);
  }
}

TEST_CASE("feasible: pocket of exactly the part's size is a point (dimension 0)", "[feasible]") {
  const auto pr =
      problem(rect(0, 0, 10, 10), {rect(0, 0, 4, 4), rect(6, 0, 10, 4), rect(4, 2, 6, 4)}, kB);
  check(pr, expected({rect(0, 4, 8, 8)}, {}, {P(4, 0)}), P(4, 0), 0);
  const FeasibleResult reg = detail::feasible_set_regularized(pr);
  CHECK(str(*reg.bottom_left) == "(0,4)");
}

TEST_CASE("feasible: empty feasible set", "[feasible]") {
  const auto pr = problem(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)}, rect(0, 0, 6, 6));
  check(pr, Region{}, std::nullopt, -1);
  // the part larger than the sheet: IFP = ∅
  check(problem(rect(0, 0, 3, 3), {}, rect(0, 0, 4, 1)), Region{}, std::nullopt, -1);
}

TEST_CASE("feasible: the part equal to the sheet is a point", "[feasible]") {
  check(problem(rect(0, 0, 3, 2), {}, rect(5, 5, 8, 7)), expected({}, {}, {P(-5, -5)}), P(-5, -5), 0);
}

TEST_CASE("feasible: sheet with a hole", "[feasible]") {
  SECTION("a frame corridor of exactly the part's width: F is the boundary of a square") {
    const Polygon sheet = make_polygon(rect_ring(0, 0, 10, 10), {rect_ring(2, 2, 8, 8)});
    check(problem(sheet, {}, kB),
          expected({}, {{P(0, 0), P(8, 0)}, {P(0, 0), P(0, 8)}, {P(8, 0), P(8, 8)}, {P(0, 8), P(8, 8)}}), P(0, 0),
          1);
  }
  SECTION("a wider frame: one face with a hole") {
    const Polygon sheet = make_polygon(rect_ring(0, 0, 10, 10), {rect_ring(3, 3, 7, 7)});
    check(problem(sheet, {}, kB), expected({make_polygon(rect_ring(0, 0, 8, 8), {rect_ring(1, 1, 7, 7)})}, {}),
          P(0, 0), 2);
  }
  SECTION("a hole and an obstacle: the part fits between them exactly") {
    // hole [4,6]×[2,8]; obstacle [0,0]-[2,10] at the left wall; B 2×2 in the corridor x ∈ [2,4]
    const Polygon sheet = make_polygon(rect_ring(0, 0, 10, 10), {rect_ring(4, 2, 6, 8)});
    const auto pr = problem(sheet, {rect(0, 0, 2, 10)}, kB);
    // x ∈ [2,8]: y ≤ 0 (bottom strip) or y ≥ 8 (top strip) or x = 2 (left corridor) or x ≥ 6
    check(pr, expected({rect(6, 0, 8, 8)}, {{P(2, 0), P(6, 0)}, {P(2, 8), P(6, 8)}, {P(2, 0), P(2, 8)}}), P(2, 0),
          1);
  }
}

TEST_CASE("feasible: non-convex obstacle (a U) with a notch of exactly the part's width", "[feasible]") {
  const Polygon u = poly({{2, 0}, {8, 0}, {8, 6}, {6, 6}, {6, 2}, {4, 2}, {4, 6}, {2, 6}});
  const auto pr = problem(rect(0, 0, 10, 10), {u}, kB);
  // the notch is a crack of NFP(U, B); the wall strips x ∈ [0,2], [8,10] are IFP ∩ closure seams
  check(pr, expected({rect(0, 6, 8, 8)}, {{P(0, 0), P(0, 6)}, {P(4, 2), P(4, 6)}, {P(8, 0), P(8, 6)}}), P(0, 0), 1);
  const FeasibleResult reg = detail::feasible_set_regularized(pr);
  CHECK(reg.feasible.edges.empty());
  CHECK(str(*reg.bottom_left) == "(0,6)");
}

TEST_CASE("feasible: obstacle exactly one part width from the sheet wall (seam with the IFP boundary)",
          "[feasible]") {
  const auto pr = problem(rect(0, 0, 10, 10), {rect(2, 0, 4, 6)}, kB);
  check(pr, expected({rect(4, 0, 8, 8), rect(0, 6, 4, 8)}, {{P(0, 0), P(0, 6)}}), P(0, 0), 1);
  const FeasibleResult reg = detail::feasible_set_regularized(pr);
  CHECK(str(*reg.bottom_left) == "(4,0)");
  CHECK(reg.dimension == 2);
}

TEST_CASE("feasible: non-convex moving part (an L) in an L-shaped pocket", "[feasible]") {
  // sheet 4×4; obstacle = the complement of an L of arms width 1 in the lower-left corner, so the
  // L-shaped part fits exactly at the origin only
  const Polygon l = poly({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  const Polygon obstacle = poly({{3, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 3}, {1, 3}, {1, 1}, {3, 1}});
  check(problem(rect(0, 0, 4, 4), {obstacle}, l), expected({}, {}, {P(0, 0)}), P(0, 0), 0);
}

TEST_CASE("feasible: clearance 1/2 against a full-height wall (octagon exact here)", "[feasible][clearance]") {
  const auto pr = problem(rect(0, 0, 10, 10), {rect(4, 0, 6, 10)}, kB, Rational(1, 2));
  const Polygon left = make_polygon({P("1/2", "1/2"), P("3/2", "1/2"), P("3/2", "15/2"), P("1/2", "15/2")}, {});
  const Polygon right = make_polygon({P("13/2", "1/2"), P("15/2", "1/2"), P("15/2", "15/2"), P("13/2", "15/2")}, {});
  check(pr, expected({left, right}, {}), P("1/2", "1/2"), 2, /*exact=*/false);
}

TEST_CASE("feasible: clearance 1/2 in a slot of width 2 + 2σ (octagon chamfer at the corners)",
          "[feasible][clearance]") {
  // slot x ∈ [4,7] between [0,4]×[0,6] and [7,11]×[0,6]: B (2 wide) fits on x = 9/2 exactly.
  // Above the slot the octagon's chamfers x + y ≥ 10 + c and y − x ≥ 1 + c (c = 707107/10^6) cut a
  // V whose tip (9/2, 11/2 + c) is where the segment meets the face.
  const auto pr = problem(rect(0, 0, 11, 10), {rect(0, 0, 4, 6), rect(7, 0, 11, 6)}, kB, Rational(1, 2));
  CHECK(detail::octagon_c(Rational(1, 2)) == Q("707107/1000000"));
  const Polygon face = make_polygon({P("1/2", "13/2"), P("4207107/1000000", "13/2"), P("9/2", "6207107/1000000"),
                                     P("4792893/1000000", "13/2"), P("17/2", "13/2"), P("17/2", "15/2"),
                                     P("1/2", "15/2")},
                                    {});
  check(pr, expected({face}, {{P("9/2", "1/2"), P("9/2", "6207107/1000000")}}), P("9/2", "1/2"), 1, false);
  // conservative: (83/20, 162/25) is at distance² 0.2529 ≥ σ² from the corner (4,6), so in F_σ, but
  // x + y = 10.63 < 10 + c puts it under the chamfer: F_σ \ F'
  CHECK(detail::satisfies_clearance(pr, P("83/20", "162/25")));
  CHECK_FALSE(contains_point(feasible_set(pr).feasible, P("83/20", "162/25")));
}

TEST_CASE("feasible: the octagon contains the disk (c² ≥ 2σ²) and is exact on the axes", "[feasible][clearance]") {
  for (const char* s : {"1/2", "1", "3/7", "1e-9", "1000"}) {
    const Rational sigma = Q(s), c = detail::octagon_c(sigma);
    CHECK(c * c >= 2 * sigma * sigma);
    const Polygon oct = detail::clearance_octagon(sigma);
    CHECK(oct.outer.size() == 8);
    const Box2 b = bounding_box(oct);
    CHECK(b.max.x == sigma);
    CHECK(b.min.y == -sigma);
  }
  // B ⊕ P by the two independent constructions
  const Polygon l = poly({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  const Polygon g1 = detail::grown_by_octagon_reference(l, Rational(1, 4));
  const Nfp g2 = nfp(l, detail::clearance_octagon(Rational(1, 4)));
  REQUIRE(g2.closure.size() == 1);
  CHECK(difference({g1}, g2.closure).empty());
  CHECK(difference(g2.closure, {g1}).empty());
}

TEST_CASE("feasible: negative clearance is rejected", "[feasible]") {
  auto pr = problem(rect(0, 0, 4, 4), {}, kB, Rational(-1));
  try {
    feasible_set(pr);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::invalid_argument);
    CHECK(e.message() == "clearance must be >= 0");
  }
}

// A tiny greedy nester (issue #2, "tight bottom-left steps"): unit-grid rectangles placed one after
// another at the bottom-left point of F; the fast path must find exactly the reference's point at
// every step. Prints how many steps had a lower-dimensional bottom-left.
TEST_CASE("feasible: tight bottom-left steps of a greedy nester", "[feasible][greedy]") {
  const std::vector<std::pair<int, int>> parts{{2, 1}, {1, 2}, {2, 2}, {1, 1}, {3, 1}, {1, 3}, {2, 1}, {1, 2},
                                               {2, 2}, {1, 1}, {3, 1}, {1, 1}, {2, 1}, {1, 2}, {1, 1}, {2, 2},
                                               {1, 1}, {1, 1}, {2, 1}, {1, 1}, {1, 2}, {1, 1}, {3, 1}, {1, 1}};
  int steps = 0, placed = 0, lower_dim = 0, regularized_misses = 0;
  for (const auto& sheet : {rect(0, 0, 6, 5), rect(0, 0, 7, 4)}) {
    std::vector<Polygon> obstacles;
    for (const auto& [w, h] : parts) {
      const auto pr = problem(sheet, obstacles, rect(0, 0, w, h));
      const FeasibleResult fast = feasible_set(pr);
      const FeasibleResult ref = feasible_set_reference(pr);
      ++steps;
      INFO("step " << steps << " part " << w << "x" << h << "\nfast " << str(fast.feasible) << "\nref  "
                   << str(ref.feasible));
      REQUIRE(same_region(fast.feasible, ref.feasible));
      REQUIRE(str(fast.feasible) == str(ref.feasible));
      REQUIRE(fast.bottom_left.has_value() == ref.bottom_left.has_value());
      REQUIRE(fast.dimension == ref.dimension);
      if (!fast.bottom_left) continue;
      REQUIRE(*fast.bottom_left == *ref.bottom_left);
      if (fast.dimension < 2) ++lower_dim;
      const FeasibleResult reg = detail::feasible_set_regularized(pr);
      if (!reg.bottom_left || *reg.bottom_left != *fast.bottom_left) ++regularized_misses;
      obstacles.push_back(translated(pr.moving, *fast.bottom_left));
      ++placed;
    }
  }
  WARN("greedy nester: " << steps << " steps, " << placed << " placed, " << lower_dim
                         << " with a lower-dimensional bottom-left, " << regularized_misses
                         << " where the regularized bottom-left differs");
  CHECK(placed > 10);
  CHECK(lower_dim > 0);
}

// The problem documents in tests/fixtures/nest2d/feasible_*.json (also used by the CLI tests):
// their exact bottom-left points and dimensions, both paths.
TEST_CASE("feasible: fixture problem documents", "[feasible]") {
  auto load = load_problem;
  struct Want {
    const char* file;
    const char* bl;
    int dim;
  };
  for (const Want& w : {Want{"feasible_slot.json", "(4,0)", 1}, Want{"feasible_pocket.json", "(4,0)", 0},
                        Want{"feasible_empty.json", "", -1}, Want{"feasible_clearance_slot.json", "(9/2,1/2)", 1},
                        Want{"feasible_sheet_hole_frame.json", "(0,0)", 1}}) {
    INFO(w.file);
    const FeasibleProblem pr = load(w.file);
    const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
    CHECK(same_region(fast.feasible, ref.feasible));
    CHECK((fast.bottom_left ? str(*fast.bottom_left) : std::string()) == w.bl);
    CHECK((ref.bottom_left ? str(*ref.bottom_left) : std::string()) == w.bl);
    CHECK(fast.dimension == w.dim);
    CHECK(ref.dimension == w.dim);
  }
}

TEST_CASE("feasible: clearance on a diamond sheet, octagon empty but a placement exists (issue #14 item 4)",
          "[feasible][clearance]") {
  const Rational d = Q("1.4142136");  // d² = 2.00000010642496 ≥ 2 > c² … and d < c = 1.414214
  REQUIRE(d * d >= 2);
  REQUIRE(d < detail::octagon_c(1));
  const FeasibleProblem pr = load_problem("feasible_diamond_clearance.json");
  // the octagon alone finds nothing (this was the whole answer before the fix: exit 1)
  CHECK(detail::feasible_set_regularized(pr).feasible.empty());
  CHECK(detail::satisfies_clearance(pr, P(0, 0)));  // the hand-derived witness, exact
  for (const FeasibleResult& r : {feasible_set(pr), feasible_set_reference(pr)}) {
    INFO(str(r.feasible));
    CHECK(r.decided);
    CHECK_FALSE(r.exact);
    REQUIRE(r.bottom_left.has_value());
    CHECK(in_diamond_f_sigma(d, *r.bottom_left));
    CHECK(detail::satisfies_clearance(pr, *r.bottom_left));
    // F ⊆ F_σ (convex): every vertex of every part is in the hand-derived set
    for (const Polygon& f : r.feasible.faces)
      for (const Point2& v : f.outer) CHECK(in_diamond_f_sigma(d, v));
    for (const Segment2& e : r.feasible.edges) CHECK((in_diamond_f_sigma(d, e.a) && in_diamond_f_sigma(d, e.b)));
    for (const Point2& v : r.feasible.points) CHECK(in_diamond_f_sigma(d, v));
  }
}

TEST_CASE("feasible: clearance on a diamond sheet, d² < 2: emptiness proven", "[feasible][clearance]") {
  const Rational d = Q("1.4142135");
  REQUIRE(d * d < 2);  // by hand F_σ = ∅
  const FeasibleProblem pr = load_problem("feasible_diamond_clearance_empty.json");
  for (const FeasibleResult& r : {feasible_set(pr), feasible_set_reference(pr)}) {
    CHECK(r.decided);
    CHECK(r.exact);  // the inscribed-polygon superset is empty
    CHECK(r.feasible.empty());
    CHECK(r.dimension == -1);
  }
}

TEST_CASE("feasible: clearance on a diamond sheet, d − √2 ≈ 4e-40: undecided, never 'cannot be placed'",
          "[feasible][clearance]") {
  const FeasibleProblem pr = load_problem("feasible_diamond_clearance_undecided.json");
  REQUIRE(detail::satisfies_clearance(pr, P(0, 0)));  // a placement exists, so "empty" would be wrong
  const FeasibleResult r = feasible_set(pr);
  CHECK(r.feasible.empty());
  CHECK_FALSE(r.bottom_left.has_value());
  CHECK_FALSE(r.decided);
  CHECK_FALSE(r.exact);
  CHECK(r.undecided_reason.find("emptiness is not proven") != std::string::npos);
}

TEST_CASE("feasible: clearance polygons bracket the disk", "[feasible][clearance]") {
  FeasibleProblem pr;
  pr.sheet = make_polygon({P(0, 0), P(4, 3), P(0, 5)}, {});  // edge (0,0)-(4,3) has length 5: normal (3,-4)/5
  pr.moving = rect(0, 0, 1, 1);
  for (int level = 1; level <= 3; ++level) {
    const auto dirs = detail::clearance_directions(pr, level);
    for (const Point2& u : dirs) CHECK(u.x * u.x + u.y * u.y == 1);
    CHECK(std::find(dirs.begin(), dirs.end(), P("3/5", "-4/5")) != dirs.end());
    CHECK(std::find(dirs.begin(), dirs.end(), P("-3/5", "4/5")) != dirs.end());
    const Rational s = Q("3/7");
    const Polygon out = detail::circumscribed_polygon(dirs, s), in = detail::inscribed_polygon(dirs, s);
    // every vertex of the inner one is on the circle, every edge of the outer one touches it
    for (const Point2& v : in.outer) CHECK(v.x * v.x + v.y * v.y == s * s);
    for (size_t i = 0; i < out.outer.size(); ++i)
      CHECK(squared_distance(P(0, 0), out.outer[i], out.outer[(i + 1) % out.outer.size()]) == s * s);
    CHECK(out.outer.size() == dirs.size());
  }
}

TEST_CASE("feasible: clearance pocket with a diagonal chamfer: the exact point is found by a vertex check",
          "[feasible][clearance]") {
  // Sheet [0,3]² with the corner cut through (3, 1+d), (1+d, 3), i.e. x + y = 4 + d, d = √2 rounded up
  // at 10^-38; B the unit square, σ = 1. By hand: the axis walls force p = (1,1) (3 = 1 + 2σ), and
  // there the corner (2,2) of B+p is at distance d/√2 ≥ 1 (d² ≥ 2) from the cut, so F_σ = {(1,1)}.
  // The octagon needs d ≥ c = 1.414214 (F' = ∅), every finer P_out overreaches the diagonal by more
  // than d − √2 ≈ 4e-40, and the inscribed P_in gives F_in = {(1,1)}, whose vertex check succeeds.
  const FeasibleProblem pr = load_problem("feasible_chamfer_pocket_clearance.json");
  REQUIRE(detail::satisfies_clearance(pr, P(1, 1)));                 // the hand witness, exact
  CHECK_FALSE(detail::satisfies_clearance(pr, P("1", "10000001/10000000")));  // y − 1 > 0: the top wall
  CHECK(detail::feasible_set_regularized(pr).feasible.empty());        // the octagon alone: "empty"
  for (const FeasibleResult& r : {feasible_set(pr), feasible_set_reference(pr)}) {
    CHECK(r.decided);
    CHECK_FALSE(r.exact);
    CHECK(same_region(r.feasible, Region{{}, {}, {P(1, 1)}}));
    REQUIRE(r.bottom_left.has_value());
    CHECK(*r.bottom_left == P(1, 1));
    CHECK(r.dimension == 0);
  }
}

// Issue #14 "one filtered kernel": the pruning boxes are the kernel's outward-rounded boxes.
namespace {
Point2 scaled_pt(const Point2& v, const Rational& k) { return {v.x * k, v.y * k}; }
Polygon scaled(const Polygon& p, const Rational& k) {
  Polygon q = p;
  for (Point2& v : q.outer) v = scaled_pt(v, k);
  for (Ring& h : q.holes)
    for (Point2& v : h) v = scaled_pt(v, k);
  return q;
}
Region scaled(const Region& r, const Rational& k) {
  Region q;
  for (const Polygon& f : r.faces) q.faces.push_back(scaled(f, k));
  for (const Segment2& e : r.edges) q.edges.push_back({scaled_pt(e.a, k), scaled_pt(e.b, k)});
  for (const Point2& p : r.points) q.points.push_back(scaled_pt(p, k));
  detail::finish_region(q);
  return q;
}
Rational ten_to(int e) {
  mpz_class z;
  mpz_ui_pow_ui(z.get_mpz_t(), 10, e);
  return Rational(z);
}
}  // namespace

// The old boxes (double ± 1e-12·|d|) were NaN for |coordinates| ≥ 2^1024 (inf − inf), so every
// box test failed and feasible_combine dropped every boundary segment (empty F; seen failing
// before the fix). A 2-wide sheet and part: A = the segment x = 0, y ∈ [0, 8]; the obstacle
// [0,2]×[4,6] has closure [−2,2]×[2,6], so F = {0}×([0,2] ∪ [6,8]) by hand; everything scaled by
// k = 10^400 (a homothety). A and the NFP are scaled exactly and fed to feasible_combine directly:
// nfp() and difference() go through CGAL, which crashes at such magnitudes (a separate limit).
TEST_CASE("feasible_combine: coordinates beyond the double range (outward boxes)", "[feasible][kernel]") {
  const Rational k = ten_to(400);
  const Region a = ifp(rect(0, 0, 2, 10), kB);
  REQUIRE(same_region(a, expected({}, {{P(0, 0), P(0, 8)}})));
  const std::vector<Nfp> nfps = detail::relevant_nfps(a, {rect(0, 4, 2, 6)}, kB);
  std::vector<Nfp> big;
  for (const Nfp& n : nfps) {
    Nfp m;
    for (const Polygon& p : n.closure) m.closure.push_back(scaled(p, k));
    for (const Segment2& e : n.crack_edges) m.crack_edges.push_back({scaled_pt(e.a, k), scaled_pt(e.b, k)});
    for (const Point2& p : n.crack_points) m.crack_points.push_back(scaled_pt(p, k));
    big.push_back(m);
  }
  Region got = detail::feasible_combine(scaled(a, k), big, true);
  detail::finish_region(got);
  const Region want = scaled(expected({}, {{P(0, 0), P(0, 2)}, {P(0, 6), P(0, 8)}}), k);
  INFO("got: " << str(got));
  CHECK(same_region(got, want));
}

// The slot and pocket cases above scaled by a tiny and a non-dyadic k: the whole path, fast and
// reference, against the scaled hand answers.
TEST_CASE("feasible: slot and pocket at tiny and non-dyadic scales", "[feasible][kernel]") {
  for (const Rational& k : std::vector<Rational>{Rational(1) / ten_to(400), Rational(3, 7)}) {
    INFO("k has " << to_string(k).size() << " characters");
    auto sc = [&](std::vector<Polygon> ps) {
      for (Polygon& p : ps) p = scaled(p, k);
      return ps;
    };
    check(problem(scaled(rect(0, 0, 10, 10), k), sc({rect(0, 0, 4, 6), rect(6, 0, 10, 6)}), scaled(kB, k)),
          scaled(expected({rect(0, 6, 8, 8)}, {{P(4, 0), P(4, 6)}}), k), scaled_pt(P(4, 0), k), 1);
    check(problem(scaled(rect(0, 0, 10, 10), k), sc({rect(0, 0, 4, 4), rect(6, 0, 10, 4), rect(4, 2, 6, 4)}),
                  scaled(kB, k)),
          scaled(expected({rect(0, 4, 8, 8)}, {}, {P(4, 0)}), k), scaled_pt(P(4, 0), k), 0);
  }
}

// Fresh-seed CI failure (RC seed 275682422, shrunk): the Boolean difference returns one face whose
// outer ring passes twice through C = (539/4608, ·) — two faces pinched at C. finish_region dropped
// the second visit of C as a straight vertex (F, C, G are collinear), leaving C on the edge F→G: a
// ring that touches itself, which the reference (two faces sharing the vertex C) and CGAL's
// difference disagreed on. By hand: the pinched point set is the two simple faces meeting at C.
TEST_CASE("feasible: a face pinched at a vertex is two faces, not a self-touching ring", "[feasible][kernel]") {
  const Rational d60 = Rational(1) / Rational(mpz_class(1) << 60);
  auto q = [](long n, long d) { return Q((std::to_string(n) + "/" + std::to_string(d)).c_str()); };
  auto big = [&](const char* n) -> Rational { return Rational(mpz_class(n)) * d60; };
  const Polygon sheet = make_polygon({{q(3, 1024), q(15, 1024)}, {q(9, 1024), q(3, 1024)}, {q(15, 1024), 0}, {q(3, 512), q(15, 1024)}}, {});
  const Polygon moving = make_polygon({{q(-1, 9), big("1152921504606847")}, {q(-997, 9216), big("1152921504606847")},
                                       {q(-1, 9), big("4530621225134719")}}, {});
  const Polygon obstacle = make_polygon({{q(9, 1024), q(9, 1024)}, {q(3, 256), q(9, 1024)}, {q(3, 256), q(3, 256)}, {q(9, 1024), q(3, 256)}}, {});
  const FeasibleProblem pr = problem(sheet, {obstacle}, moving);
  const FeasibleResult fast = feasible_set(pr), ref = feasible_set_reference(pr);
  INFO("sheet " << str(Region{{sheet}, {}, {}}) << "\nmoving " << str(Region{{moving}, {}, {}}) << "\nobstacle " << str(Region{{obstacle}, {}, {}}));
  INFO("fast " << str(fast.feasible) << "\nref  " << str(ref.feasible));
  const Point2 c{q(539, 4608), big("8980177656976769")};
  for (const FeasibleResult* r : {&fast, &ref}) {
    REQUIRE(r->feasible.faces.size() == 2);
    for (const Polygon& f : r->feasible.faces) {
      CHECK_NOTHROW(make_polygon(f.outer, f.holes));  // each face is a simple polygon
      CHECK(std::count(f.outer.begin(), f.outer.end(), c) == 1);
    }
  }
  CHECK(same_region(fast.feasible, ref.feasible));
  CHECK(str(fast.feasible) == str(ref.feasible));
}
