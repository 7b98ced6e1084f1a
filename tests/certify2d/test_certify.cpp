// Unit tests for `certify` (issue #3): every check positive and negative with exact values,
// adversarial near-degenerate cases, rotations, claims, and formats.
#include <catch2/catch.hpp>

#include <cmath>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/predicates.hpp"
#include "tests/certify2d/certified.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::certify;
using packoracle::test::Certified;
using packoracle::test::Q;

namespace {

Certified run(const std::string& text, Options opt = {}, NumberModel model = NumberModel::decimal) {
  ReadRequest rq;
  rq.layout_path = "test.json";
  rq.numbers = model;
  opt.numbers = model;
  auto layouts = read_layouts(parse_json_exact(text, "test"), rq);
  REQUIRE(layouts.size() == 1);
  return certify::certify(layouts[0], opt);
}

// A strip W×H with square items of the given sides placed at the given translations.
std::string strip_doc(const std::string& w, const std::string& h, const std::string& items, const std::string& placements) {
  return R"({"packoracle_layout": 1, "strip": {"width": )" + w + R"(, "height": )" + h + R"(}, "items": [)" + items +
         R"(], "placements": [)" + placements + "]}";
}
const std::string kUnit = R"({"id": "u", "shape": {"outer": [[0,0],[1,0],[1,1],[0,1]]}, "demand": 2, "orientations": "any"})";
std::string at(const std::string& x, const std::string& y, const std::string& item = "u", const std::string& rot = "0") {
  return R"({"item": ")" + item + R"(", "rotation": ")" + rot + R"(", "translation": [")" + x + R"(", ")" + y + R"("]})";
}
std::string kind_of(const Certified& r, size_t k) { return r.doc["violations"][k]["kind"].get<std::string>(); }
Point2 witness(const OrderedJson& v) { return {Q(v["witness"][0].get<std::string>().c_str()), Q(v["witness"][1].get<std::string>().c_str())}; }

}  // namespace

TEST_CASE("overlap: exact area and verified witness; disjoint negative", "[certify]") {
  Certified r = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("1/2", "1/4")));
  CHECK(r.verdict == Verdict::infeasible);
  CHECK(r.overlapping_pairs == 1);
  const auto& v = r.doc["violations"][0];
  CHECK(v["kind"] == "overlap");
  CHECK(v["area"] == "3/8");  // (1 − 1/2)·(1 − 1/4)
  CHECK(v["items"] == OrderedJson::array({0, 1}));
  const Point2 w = witness(v);
  CHECK(locate(w, r.figure.placed[0]) == Location::inside);
  CHECK(locate(w, r.figure.placed[1]) == Location::inside);
  CHECK(r.doc["metrics"]["union_area"] == "13/8");

  Certified ok = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("2", "0")));
  CHECK(ok.verdict == Verdict::feasible);
  CHECK(ok.overlapping_pairs == 0);
  CHECK(ok.touching_pairs == 0);
  CHECK(ok.doc["metrics"]["placed_area"] == "2");
  CHECK(ok.doc["metrics"]["density"] == "1/50");
}

TEST_CASE("touching is not overlapping; --touching forbidden rejects it", "[certify]") {
  const std::string doc = strip_doc("10", "10", kUnit, at("0", "0") + "," + at("1", "1/2"));
  Certified r = run(doc);
  CHECK(r.verdict == Verdict::feasible);
  CHECK(r.touching_pairs == 1);
  Options o;
  o.touching = Touching::forbidden;
  Certified f = run(doc, o);
  CHECK(f.verdict == Verdict::infeasible);
  REQUIRE(f.doc["violations"].size() == 1);
  CHECK(kind_of(f, 0) == "touching");
  // corner-to-corner contact is touching too
  Certified corner = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("1", "1")));
  CHECK(corner.touching_pairs == 1);
  CHECK(corner.verdict == Verdict::feasible);
}

TEST_CASE("strip containment: exactly on the wall is inside; beyond it reports the exact area", "[certify]") {
  Certified wall = run(strip_doc("2", "1", kUnit, at("0", "0") + "," + at("1", "0")));
  CHECK(wall.verdict == Verdict::feasible);
  CHECK(wall.container_violations == 0);
  CHECK(wall.doc["metrics"]["utilization"] == "1");
  Certified out = run(strip_doc("2", "1", kUnit, at("0", "0") + "," + at("5/4", "0")));
  CHECK(out.verdict == Verdict::infeasible);
  REQUIRE(out.container_violations == 1);
  const auto& v = out.doc["violations"][0];
  CHECK(v["kind"] == "outside_container");
  CHECK(v["item"] == 1);
  CHECK(v["area_outside"] == "1/4");
  const Point2 w = witness(v);
  CHECK(w.x > 2);
  CHECK(locate(w, out.figure.placed[1]) == Location::inside);
}

TEST_CASE("non-convex sheet: full containment, not vertex-only", "[certify]") {
  // L-shaped sheet; the triangle's three vertices lie in the sheet but its hypotenuse cuts the notch
  const std::string sheet = R"("sheet": {"outer": [[0,0],[4,0],[4,1],[1,1],[1,4],[0,4]]})";
  const std::string tri = R"({"id": "t", "shape": {"outer": [[0,0],[2.5,0],[0,2.5]]}})";
  const std::string doc = R"({"packoracle_layout": 1, )" + sheet + R"(, "items": [)" + tri + R"(], "placements": [)" +
                          at("1/2", "1/2", "t") + "]}";
  Certified r = run(doc);
  CHECK(r.verdict == Verdict::infeasible);
  REQUIRE(r.container_violations == 1);
  CHECK(r.doc["violations"][0]["area_outside"] == "9/8");
  const Point2 w = witness(r.doc["violations"][0]);
  CHECK(w.x > 1);
  CHECK(w.y > 1);
  // inside one arm: feasible
  const std::string doc2 = R"({"packoracle_layout": 1, )" + sheet + R"(, "items": [{"id": "s", "shape": {"outer": [[0,0],[3,0],[3,1],[0,1]]}}], "placements": [)" +
                           at("1", "0", "s") + "]}";
  CHECK(run(doc2).verdict == Verdict::feasible);
}

TEST_CASE("sheet holes: overlap reported with area, touching the hole is legal", "[certify]") {
  const std::string sheet = R"("sheet": {"outer": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[4,4],[6,4],[6,6],[4,6]]]})";
  auto doc = [&](const std::string& x, const std::string& y) {
    return R"({"packoracle_layout": 1, )" + sheet + R"(, "items": [{"id": "s", "shape": {"outer": [[0,0],[2,0],[2,2],[0,2]]}}], "placements": [)" + at(x, y, "s") + "]}";
  };
  Certified bad = run(doc("3", "3"));
  CHECK(bad.verdict == Verdict::infeasible);
  REQUIRE(bad.hole_violations == 1);
  CHECK(bad.doc["violations"][0]["kind"] == "in_hole");
  CHECK(bad.doc["violations"][0]["area"] == "1");
  Certified ok = run(doc("2", "4"));  // right edge on the hole's left edge
  CHECK(ok.verdict == Verdict::feasible);
  // an item surrounding the hole completely also overlaps it
  Certified around = run(R"({"packoracle_layout": 1, )" + sheet + R"(, "items": [{"id": "b", "shape": {"outer": [[0,0],[4,0],[4,4],[0,4]]}}], "placements": [)" + at("3", "3", "b") + "]}");
  CHECK(around.hole_violations == 1);
  CHECK(around.doc["violations"][0]["area"] == "4");
}

TEST_CASE("demand: missing and extra copies; exact demand passes", "[certify]") {
  Certified missing = run(strip_doc("10", "10", kUnit, at("0", "0")));
  CHECK(missing.verdict == Verdict::infeasible);
  REQUIRE(missing.demand_violations == 1);
  CHECK(missing.doc["violations"][0]["problem"] == "missing");
  CHECK(missing.doc["violations"][0]["placed"] == 1);
  CHECK(missing.doc["violations"][0]["demand"] == 2);
  Certified extra = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("2", "0") + "," + at("4", "0")));
  CHECK(extra.doc["violations"][0]["problem"] == "extra");
  CHECK(run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("2", "0"))).demand_violations == 0);
}

TEST_CASE("orientation: angles compared modulo 360 exactly", "[certify]") {
  const std::string item = R"({"id": "r", "shape": {"outer": [[0,0],[2,0],[2,1],[0,1]]}, "orientations": [0, 270]})";
  // −90 ≡ 270: allowed; the rotated rectangle is [0,1]×[−2,0] + t
  Certified ok = run(strip_doc("10", "10", item, at("1", "3", "r", "-90")));
  CHECK(ok.verdict == Verdict::feasible);
  CHECK(bounding_box(ok.figure.placed[0]).min.y == 1);
  Certified bad = run(strip_doc("10", "10", item, at("3", "1", "r", "450")));  // 450 ≡ 90
  CHECK(bad.verdict == Verdict::infeasible);
  REQUIRE(bad.orientation_violations == 1);
  CHECK(bad.doc["violations"][0]["rotation_mod_360"] == "90");
  // −180 is exact: (x, y) ↦ (−x, −y)
  const std::string any = R"({"id": "r", "shape": {"outer": [[0,0],[2,0],[2,1],[0,1]]}, "orientations": [180]})";
  Certified half = run(strip_doc("10", "10", any, at("2", "1", "r", "-180")));
  CHECK(half.verdict == Verdict::feasible);
  CHECK(bounding_box(half.figure.placed[0]).min.x == 0);
}

TEST_CASE("spacing and margin: exact squared distances", "[certify]") {
  const std::string doc = strip_doc("10", "10", kUnit, at("1", "1") + "," + at("9/4", "1"));  // gap 1/4
  Options o;
  o.spacing = Q("1/2");
  Certified r = run(doc, o);
  CHECK(r.verdict == Verdict::infeasible);
  REQUIRE(r.clearance_violations == 1);
  CHECK(r.doc["violations"][0]["distance2"] == "1/16");
  o.spacing = Q("1/4");  // exactly the gap: allowed (≥)
  CHECK(run(doc, o).verdict == Verdict::feasible);
  Options m;
  m.margin = Q("3/2");
  Certified mr = run(doc, m);
  CHECK(mr.verdict == Verdict::infeasible);
  CHECK(mr.doc["violations"][0]["kind"] == "margin");
  CHECK(mr.doc["violations"][0]["distance2"] == "1");
  m.margin = 1;
  CHECK(run(doc, m).verdict == Verdict::feasible);
}

TEST_CASE("part in part: an item in another item's hole of exactly its size is legal", "[certify]") {
  const std::string host = R"({"id": "host", "shape": {"outer": [[0,0],[26,0],[26,26],[0,26]], "holes": [[[5,5],[21,5],[21,21],[5,21]]]}})";
  const std::string fill = R"({"id": "fill", "shape": {"outer": [[0,0],[16,0],[16,16],[0,16]]}})";
  Certified r = run(strip_doc("30", "30", host + "," + fill, at("0", "0", "host") + "," + at("5", "5", "fill")));
  CHECK(r.verdict == Verdict::feasible);
  CHECK(r.touching_pairs == 1);
  CHECK(r.doc["metrics"]["placed_area"] == "676");  // 26² − 16² + 16²
  Certified shifted = run(strip_doc("30", "30", host + "," + fill, at("0", "0", "host") + "," + at("11/2", "5", "fill")));
  CHECK(shifted.verdict == Verdict::infeasible);
  CHECK(shifted.doc["violations"][0]["area"] == "8");  // 1/2 × 16
}

TEST_CASE("quality zones: min_quality q may use zones of quality >= q only", "[certify]") {
  auto doc = [](const std::string& mq) {
    return R"({"packoracle_layout": 1, "sheet": {"outer": [[0,0],[10,0],[10,10],[0,10]]}, "zones": [{"quality": 2, "shape": {"outer": [[0,0],[2,0],[2,2],[0,2]]}}], "items": [{"id": "a", "shape": {"outer": [[0,0],[1,0],[1,1],[0,1]]})" +
           mq + R"(}], "placements": [{"item": "a", "translation": [1.5, 1.5]}]})";
  };
  CHECK(run(doc(R"(, "min_quality": 2)")).verdict == Verdict::feasible);
  CHECK(run(doc(R"(, "min_quality": 1)")).verdict == Verdict::feasible);
  Certified hi = run(doc(R"(, "min_quality": 3)"));
  CHECK(hi.verdict == Verdict::infeasible);
  REQUIRE(hi.zone_violations == 1);
  CHECK(hi.doc["violations"][0]["area"] == "1/4");
  CHECK(run(doc("")).zone_violations == 1);  // no min_quality: no zone
}

TEST_CASE("1-ulp overlaps under binary64 and binary32", "[certify][adversarial]") {
  // 1 − 2^-53 is a double; 1 − 2^-24 is a float
  const std::string d64 = "0.99999999999999988897769753748434595763683319091796875";
  const std::string d32 = "0.999999940395355224609375";
  Certified a = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at(d64, "0")), {}, NumberModel::binary64);
  CHECK(a.verdict == Verdict::infeasible);
  CHECK(a.doc["violations"][0]["area"] == "1/9007199254740992");
  // binary32 rounds 1 − 2^-53 to 1: the squares only touch
  Certified b = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at(d64, "0")), {}, NumberModel::binary32);
  CHECK(b.verdict == Verdict::feasible);
  CHECK(b.touching_pairs == 1);
  Certified c = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at(d32, "0")), {}, NumberModel::binary32);
  CHECK(c.doc["violations"][0]["area"] == "1/16777216");
  // decimal text 0.1 + 0.2 style: 0.3 exact vs double
  Certified dec = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("0.99999999999999999999", "0")));
  CHECK(dec.doc["violations"][0]["area"] == "1/100000000000000000000");
  Certified dec64 = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("0.99999999999999999999", "0")), {}, NumberModel::binary64);
  CHECK(dec64.verdict == Verdict::feasible);  // rounds to 1.0
}

TEST_CASE("slivers and vertex on edge", "[certify][adversarial]") {
  const std::string bar = R"({"id": "bar", "shape": {"outer": [[0,0],[1000,0],[1000,1],[0,1]]}, "demand": 2})";
  Certified s = run(strip_doc("2000", "10", bar, at("0", "0", "bar") + "," + at("1/2", "0.999999999", "bar")));
  CHECK(s.verdict == Verdict::infeasible);
  CHECK(s.doc["violations"][0]["area"] == "1999/2000000000");  // 999.5 × 10^-9
  // a triangle whose apex lies exactly on the square's top edge: touching only
  const std::string sq = R"({"id": "u", "shape": {"outer": [[0,0],[1,0],[1,1],[0,1]]}})";
  const std::string tri = R"({"id": "tri", "shape": {"outer": [[0,1],[-1,0],[1,0]]}})";
  Certified v = run(strip_doc("10", "10", sq + "," + tri, at("2", "0") + "," + at("5/2", "1", "tri")));
  // the triangle's base runs along y = 1 from x = 3/2 to 7/2, sharing the square's top edge [2, 3]
  CHECK(v.overlapping_pairs == 0);
  CHECK(v.touching_pairs == 1);
  const std::string down = R"({"id": "tri", "shape": {"outer": [[0,0],[1,1],[-1,1]]}})";  // apex at the origin
  Certified apex = run(strip_doc("10", "10", sq + "," + down, at("2", "0") + "," + at("5/2", "1", "tri")));
  CHECK(apex.touching_pairs == 1);
  CHECK(apex.verdict == Verdict::feasible);
  Certified in = run(strip_doc("10", "10", sq + "," + down, at("2", "0") + "," + at("5/2", "0.999999999999", "tri")));
  CHECK(in.overlapping_pairs == 1);
  CHECK(in.doc["violations"][0]["area"] == "1/1000000000000000000000000");  // (10^-12)²
}

TEST_CASE("rotations: MPFR enclosures, decided and undecided", "[certify][rotation]") {
  const TrigEnclosure e = trig_enclosure(Q("60"), 256);
  CHECK(e.cos_lo <= Q("1/2"));
  CHECK(Q("1/2") <= e.cos_hi);
  CHECK(e.cos_hi - e.cos_lo < Q("1/1000000000000000000000000000000000000000000000000000000000000"));
  const TrigEnclosure t = trig_enclosure(Q("-330"), 256);  // ≡ 30°
  CHECK(t.sin_lo <= Q("1/2"));
  CHECK(Q("1/2") <= t.sin_hi);
  CHECK(t.cos_lo * t.cos_lo <= Q("3/4"));
  CHECK(Q("3/4") <= t.cos_hi * t.cos_hi);
  CHECK(reduce_degrees(Q("-90")) == 270);
  CHECK(reduce_degrees(Q("-180")) == 180);
  CHECK(reduce_degrees(Q("720")) == 0);

  // far apart: decided feasible with one inexact rotation reported
  Certified far = run(strip_doc("10", "10", kUnit, at("2", "2", "u", "45") + "," + at("5", "5")));
  CHECK(far.verdict == Verdict::feasible);
  CHECK(far.doc["inexact_rotations"].size() == 1);
  // deep overlap: decided infeasible
  Certified deep = run(strip_doc("10", "10", kUnit, at("2", "2", "u", "45") + "," + at("2", "2")));
  CHECK(deep.verdict == Verdict::infeasible);
  CHECK(deep.overlapping_pairs == 1);
  // the rotated square's fixed vertex (the origin of its frame) touches the other square's corner:
  // touching for the true angle, but the enclosure cannot separate it from a tiny overlap
  Certified touch = run(strip_doc("10", "10", kUnit, at("2", "2", "u", "45") + "," + at("2", "1")));
  CHECK(touch.verdict == Verdict::undecided);
  REQUIRE(touch.doc["undecided"].size() == 1);
  CHECK(touch.doc["undecided"][0]["check"] == "overlap");
  // rotated item crossing the strip wall deeply: decided outside
  Certified wall = run(strip_doc("10", "10", kUnit, at("0", "5", "u", "45") + "," + at("5", "5")));
  CHECK(wall.container_violations == 1);
  CHECK(wall.verdict == Verdict::infeasible);
}

TEST_CASE("claims: agreement to the digits given", "[certify]") {
  CHECK(agrees_to_digits_given(Q("898206358/1000000000"), "0.89821"));
  CHECK(agrees_to_digits_given(Q("898206358/1000000000"), "0.8982"));
  CHECK_FALSE(agrees_to_digits_given(Q("898206358/1000000000"), "0.89820"));
  int d = 0;
  CHECK(agrees_to_digits_given(Q("898206358/1000000000"), "8.9821e-1", &d));
  CHECK(d == 5);
  CHECK(agrees_to_digits_given(Q("1/2"), "1"));  // 0.5 rounds either way: a tie agrees
  CHECK_FALSE(agrees_to_digits_given(Q("1/3"), "0.3334"));
  const std::string doc = R"({"packoracle_layout": 1, "strip": {"width": 4, "height": 1}, "items": [{"id": "u", "shape": {"outer": [[0,0],[1,0],[1,1],[0,1]]}}], "placements": [{"item": "u"}], "claims": {"density": 0.25, "utilization": 0.35}})";
  Certified r = run(doc);
  REQUIRE(r.doc["claims"].size() == 2);
  CHECK(r.doc["claims"][0]["exact"] == "1/4");
  CHECK(r.doc["claims"][0]["agrees_to_digits_given"] == true);
  CHECK(r.doc["claims"][1]["agrees_to_digits_given"] == false);
}

TEST_CASE("invalid input gives typed errors", "[certify]") {
  auto code_of = [](const std::string& text) {
    try {
      run(text);
    } catch (const packoracle::Error& e) {
      return std::string(to_string(e.code()));
    }
    return std::string("none");
  };
  CHECK(code_of(strip_doc("10", "10", kUnit, at("0", "0", "nope"))) == "invalid_argument");
  CHECK(code_of(strip_doc("10", "10", R"({"id": "b", "shape": {"outer": [[0,0],[2,2],[2,0],[0,1]]}})", at("0", "0", "b"))) == "self_intersection");
  CHECK(code_of(R"({"packoracle_layout": 1, "strip": {"width": 1, "height": 1}, "items": [], "placements": [], "bogus": 1})") == "unknown_key");
  CHECK(code_of(R"({"something": 1})") == "invalid_argument");
}

TEST_CASE("jagua-rs instance + solution: f32 reading and the instance key", "[certify][formats]") {
  const std::string inst = R"({"name": "mini", "strip_height": 2.0, "items": [
    {"id": 0, "demand": 2, "allowed_orientations": [0.0, 90.0], "shape": {"type": "simple_polygon", "data": [[0,0],[1,0],[1,1],[0,1],[0,0]]}},
    {"id": 1, "demand": 1, "shape": {"type": "rectangle", "data": {"x_min": 0, "y_min": 0, "width": 1, "height": 0.5}}}]})";
  const std::string sol = R"({"strip_width": 3.1, "layout": {"container_id": 0, "placed_items": [
    {"item_id": 0, "transformation": {"rotation": 0, "translation": [0, 0]}},
    {"item_id": 0, "transformation": {"rotation": -270, "translation": [2.1, 0]}},
    {"item_id": 1, "transformation": {"rotation": 0.0, "translation": [1.05, 1.5]}}], "density": 0.40323}, "density": 0.40323})";
  const std::string dir = std::string(PACKORACLE_FIXTURES) + "/certify2d";
  ReadRequest rq;
  rq.layout_path = dir + "/mini.solution.json";
  rq.instance_path = dir + "/mini.instance.json";
  auto L = read_layouts(parse_json_exact(sol, "sol"), rq);
  REQUIRE(L.size() == 1);
  CHECK(L[0].kind == LayoutKind::strip);
  CHECK(*L[0].strip_width == Q("31/10"));
  Certified r = certify::certify(L[0], Options{});
  CHECK(r.verdict == Verdict::feasible);
  CHECK(r.doc["metrics"]["density"] == "25/62");  // 2.5 / (3.1 · 2)
  CHECK(r.doc["claims"][0]["agrees_to_digits_given"] == true);  // 0.403225... → 0.40323
  rq.numbers = NumberModel::binary32;
  auto L32 = read_layouts(parse_json_exact(sol, "sol"), rq);
  CHECK(*L32[0].strip_width == Q("13002342/4194304"));  // float(3.1) = 13002342 · 2^-22
  (void)inst;
}

TEST_CASE("jagua-rs bin packing: bins with holes, quality zones, stock", "[certify][formats]") {
  ReadRequest rq;
  rq.layout_path = std::string(PACKORACLE_FIXTURES) + "/certify2d/bpp_mini.solution.json";
  auto ok = read_layouts(rq);
  REQUIRE(ok.size() == 1);
  CHECK(ok[0].kind == LayoutKind::bins);
  CHECK(ok[0].containers.size() == 2);
  Certified r = certify::certify(ok[0], Options{});
  CHECK(r.verdict == Verdict::feasible);  // item 1 touches the hole's corner only
  CHECK(r.doc["metrics"]["utilization"] == "1/11");  // 11 / (96 + 25)
  rq.layout_path = std::string(PACKORACLE_FIXTURES) + "/certify2d/bpp_mini_bad.solution.json";
  Certified b = certify::certify(read_layouts(rq).at(0), Options{});
  CHECK(b.verdict == Verdict::infeasible);
  CHECK(b.hole_violations == 1);
  CHECK(b.zone_violations == 1);
  bool stock = false;
  for (const auto& v : b.doc["violations"]) {
    if (v["kind"] == "in_hole") CHECK(v["area"] == "1");
    if (v["kind"] == "quality_zone") CHECK(v["area"] == "3");
    if (v["kind"] == "stock") stock = v["bin_id"] == "1" && v["used"] == 2;
  }
  CHECK(stock);
  CHECK(b.doc["metrics"]["utilization"] == "11/146");
}

TEST_CASE("touching under --touching forbidden reports an exact contact point", "[certify]") {
  Options o;
  o.touching = Touching::forbidden;
  Certified f = run(strip_doc("10", "10", kUnit, at("0", "0") + "," + at("1", "1/2")), o);
  REQUIRE(f.doc["violations"].size() == 1);
  const auto& c = f.doc["violations"][0]["contact"];
  CHECK(c[0] == "1");
  CHECK((c[1] == "1" || c[1] == "1/2"));  // (1, 1) of the first square or (1, 1/2) of the second
}

TEST_CASE("jagua-rs ExtSPOutput: instance keys and solution in one file", "[certify][formats]") {
  const std::string doc = R"({"name": "one", "strip_height": 1, "items": [
    {"id": 0, "demand": 1, "allowed_orientations": [], "shape": {"type": "simple_polygon", "data": [[0,0],[1,0],[1,1],[0,1]]}}],
    "solution": {"strip_width": 2, "layout": {"container_id": 0, "placed_items": [
      {"item_id": 0, "transformation": {"rotation": 0.0, "translation": [0.5, 0]}}]}, "density": 0.5}})";
  Certified r = run(doc);
  CHECK(r.verdict == Verdict::feasible);
  CHECK(r.doc["format"] == "jagua-spp");
  CHECK(r.doc["metrics"]["density"] == "1/2");
  // allowed_orientations [] means no rotation: 90 is refused
  const std::string rot = R"({"name": "one", "strip_height": 1, "items": [
    {"id": 0, "demand": 1, "allowed_orientations": [], "shape": {"type": "simple_polygon", "data": [[0,0],[1,0],[1,1],[0,1]]}}],
    "solution": {"strip_width": 2, "layout": {"container_id": 0, "placed_items": [
      {"item_id": 0, "transformation": {"rotation": 90, "translation": [1, 0]}}]}}})";
  CHECK(run(rot).orientation_violations == 1);
}

// Issue #14 item 7: witnesses are constructed exactly (scan line between two vertex y's), with
// no cap on halvings; before, a needle whose edges are all long gave exit 70.
TEST_CASE("exact interior points: needles and slivers down to area 1e-700", "[certify][adversarial]") {
  for (int k : {1, 20, 130, 350, 700}) {
    std::string eps = "1e-" + std::to_string(k);
    // a needle: all three edges have length >= 10, the width is ~eps
    const Polygon needle = make_polygon({{Q("0"), Q("0")}, {Q("10"), Q("0")}, {Q("20"), Q(eps.c_str())}}, {});
    CHECK(locate(interior_point(needle), needle) == Location::inside);
    // a sliver quadrilateral with a hole-free thin wedge, and a frame with a thin hole gap
    const Polygon wedge = make_polygon({{Q("0"), Q("0")}, {Q("1"), Q(eps.c_str())}, {Q("2"), Q("0")}, {Q("1"), Q("1")}}, {});
    CHECK(locate(interior_point(wedge), wedge) == Location::inside);
    const Polygon frame = make_polygon({{Q("0"), Q("0")}, {Q("4"), Q("0")}, {Q("4"), Q("4")}, {Q("0"), Q("4")}},
                                       {{{Q("1"), Q(eps.c_str())}, {Q("1"), Q("3")}, {Q("3"), Q("3")}, {Q("3"), Q(eps.c_str())}}});
    CHECK(locate(interior_point(frame), frame) == Location::inside);
  }
  // end to end (fixture needle_outside.json; exit 70 before): a needle of area 5e-700 entirely
  // outside the strip; area_outside is the needle's area, 10·1e-700/2, by hand
  ReadRequest rq;
  rq.layout_path = packoracle::test::fixture("certify2d/needle_outside.json");
  auto layouts = read_layouts(rq);
  REQUIRE(layouts.size() == 1);
  const Certified r = certify::certify(layouts[0], Options{});
  CHECK(r.verdict == Verdict::infeasible);
  REQUIRE(r.container_violations == 1);
  const OrderedJson& v = r.doc["violations"][0];
  CHECK(Q(v["area_outside"].get<std::string>().c_str()) == Q("5e-700"));
  const Point2 w = witness(v);
  const Polygon placed = make_polygon({{Q("100"), Q("1")}, {Q("110"), Q("1")}, {Q("120"), Q("1") + Q("1e-700")}}, {});
  CHECK(locate(w, placed) == Location::inside);
  CHECK(w.x > 10);  // outside the strip [0, 10] x [0, 10]
}

// Issue #14 item 1 end to end at --mpfr-bits 64 (fixtures rot64_*.json): a 1 x 1000 item rotated
// by 0.3 resp. 0.25 degrees and a flat exact item whose bottom is the TRUE top of the rotated
// item (sin θ + 1000 cos θ, MPFR at 512 bits, 40 digits) plus 1.08e-18 resp. minus 1e-18. The
// former radius gave "infeasible" (overlap area ~1e-32 printed as p/q) resp. "feasible": the
// opposite of the truth. Now: undecided at 64 bits, the true verdict at 256 bits.
TEST_CASE("rotation radius end to end: 64-bit enclosures never give the opposite verdict", "[certify][rotation]") {
  auto certify_fixture = [](const char* name, int bits) {
    ReadRequest rq;
    rq.layout_path = packoracle::test::fixture(std::string("certify2d/") + name);
    auto layouts = read_layouts(rq);
    REQUIRE(layouts.size() == 1);
    Options o;
    o.mpfr_bits = bits;
    return certify::certify(layouts[0], o);
  };
  const Certified gap64 = certify_fixture("rot64_gap_above.json", 64);
  CHECK(gap64.verdict == Verdict::undecided);
  CHECK(gap64.overlapping_pairs == 0);
  const Certified below64 = certify_fixture("rot64_overlap_below.json", 64);
  CHECK(below64.verdict == Verdict::undecided);
  CHECK(certify_fixture("rot64_gap_above.json", 256).verdict == Verdict::feasible);
  const Certified below256 = certify_fixture("rot64_overlap_below.json", 256);
  CHECK(below256.verdict == Verdict::infeasible);
  REQUIRE(below256.overlapping_pairs == 1);
  // an area on midpoint polygons is an enclosure, never a bare p/q
  const OrderedJson& v = below256.doc["violations"][0];
  CHECK_FALSE(v.contains("area"));
  REQUIRE(v.contains("area_enclosure"));
  const Rational lo = Q(v["area_enclosure"]["lower"].get<std::string>().c_str());
  const Rational hi = Q(v["area_enclosure"]["upper"].get<std::string>().c_str());
  CHECK(lo <= hi);
  // by hand: the true corner (right angle, edges at θ and 90° − θ below the horizontal) pokes
  // d = 1e-18 into the flat item: area d²/sin 2θ = 1e-36 / sin 0.5° = 1.1459...e-34
  const double truth = 1e-36 / std::sin(0.5 * M_PI / 180);
  CHECK(lo.get_d() <= truth * (1 + 1e-9));
  CHECK(hi.get_d() >= truth * (1 - 1e-9));
  CHECK(hi - lo < Q("1e-60"));
  CHECK(below256.doc["metrics"]["max_overlap_area"].is_null());
  CHECK(below256.doc["metrics"].contains("max_overlap_area_enclosure"));
}
