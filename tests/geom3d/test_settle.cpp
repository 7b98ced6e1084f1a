// settle: the exact drop-to-contact fixpoint and exact contact features (issue #10; docs/stability.md).
// Oracles: hand-derived exact poses / contact polygons; the drop distance and overlap of the settled
// scene re-checked with certify3d's independent pieces (drop_against, classify_pair).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/certify3d.hpp"
#include "packoracle/scene3d_json.hpp"
#include "packoracle/settle3d_json.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {
Scene load(const std::string& name) { return read_scene(fixture("settle/" + name)); }
std::size_t index_of(const Scene& s, const std::string& id) {
  for (std::size_t i = 0; i < s.stones.size(); ++i)
    if (s.stones[i].id == id) return i;
  FAIL("no stone " << id);
  return 0;
}
// Independent fixpoint check: every stone's exact drop against floor and each other stone is 0, and
// no pair overlaps (certify3d's classify_pair).
void check_settled(const Scene& s) {
  for (std::size_t i = 0; i < s.stones.size(); ++i) {
    const Box3 b = bounding_box(s.stones[i].placed);
    Rational best = b.min.z - s.box.min.z;
    for (std::size_t j = 0; j < s.stones.size(); ++j) {
      if (j == i) continue;
      if (auto h = drop_against(s.stones[i].placed, s.stones[j].placed)) best = std::min(best, h->t);
      if (j > i) CHECK(classify_pair(s.stones[i].placed, s.stones[j].placed).relation != PairRelation::overlap);
    }
    CHECK(best == 0);
  }
}
}  // namespace

TEST_CASE("settle: a stack dropped in input order needs several rounds", "[settle]") {
  Scene s = load("stack3_input.json");
  SettleOptions o;
  o.order = SettleOrder::input;
  const SettleReport r = settle(s, o);
  CHECK(r.fixpoint);
  // top first: round 1 top→5 (on mid), mid→5/2 (on base), base→0; round 2 top→7/2, mid→1;
  // round 3 top→2; round 4 moves nothing.
  CHECK(r.rounds == 4);
  CHECK(r.moved_per_round == std::vector<std::size_t>{3, 2, 1, 0});
  CHECK(s.stones[index_of(s, "top")].pose.translation.z == 2);
  CHECK(s.stones[index_of(s, "mid")].pose.translation.z == 1);
  CHECK(s.stones[index_of(s, "base")].pose.translation.z == 0);
  CHECK(r.stones[index_of(s, "top")].drop == 5);
  CHECK(r.stones[index_of(s, "mid")].drop == 3);
  CHECK(r.stones[index_of(s, "base")].drop == Q("1.5"));
  check_settled(s);
  // lowest-first settles the same stack in one moving round
  Scene s2 = load("stack3_input.json");
  const SettleReport r2 = settle(s2);
  CHECK(r2.rounds == 2);
  CHECK(s2.stones[0].pose.translation.z == 2);
}

TEST_CASE("settle: contact polygons of the settled stack are exact", "[settle][contact]") {
  Scene s = load("stack3_input.json");
  const SettleReport r = settle(s);
  // mid (x in [1/2, 3/2]) on base (x in [0,1]): the square [1/2,1]×[0,1] at z = 1, normal +z into mid
  bool found = false;
  const std::size_t base = index_of(s, "base"), mid = index_of(s, "mid");
  for (const Contact& c : r.contacts) {
    if (c.other != ContactOther::stone) continue;
    if (!((c.a == base && c.b == mid) || (c.a == mid && c.b == base))) continue;
    found = true;
    CHECK(c.kind == ContactKind::polygon);
    REQUIRE(c.points.size() == 4);
    for (const Point3& p : c.points) {
      CHECK(p.z == 1);
      CHECK((p.x == Q("0.5") || p.x == 1));
      CHECK((p.y == 0 || p.y == 1));
    }
    const Rational into_mid = c.a == mid ? c.normal.z : -c.normal.z;
    CHECK(sgn(into_mid) > 0);
    CHECK(c.normal.x == 0);
    CHECK(c.normal.y == 0);
  }
  CHECK(found);
  // base on the floor: the unit square
  std::size_t floor_contacts = 0;
  for (const Contact& c : r.contacts)
    if (c.a == base && c.other == ContactOther::floor) {
      ++floor_contacts;
      CHECK(c.points.size() == 4);
    }
  CHECK(floor_contacts == 1);
}

TEST_CASE("settle: idempotent, and an overlap at the start is left in place", "[settle]") {
  Scene s = load("stack3_input.json");
  settle(s);
  const std::string once = dump(scene_document(s));
  Scene again = read_scene_json(parse_json_exact(dump(scene_document(s, fixture("settle"))), "t"), fixture("settle"));
  const SettleReport r2 = settle(again);
  CHECK(r2.rounds == 1);
  CHECK(r2.moved_per_round == std::vector<std::size_t>{0});
  CHECK(dump(scene_document(again)) == once);
  Scene ov = read_scene_json(parse_json_exact(R"({"container": {"box": {"min": [0,0,0], "max": [5,5,9]}},
    "stones": [{"id": "a", "mesh": "cube.off", "pose": {"translation": [0, 0, 3]}},
               {"id": "b", "mesh": "cube.off", "pose": {"translation": ["0.5", 0, "3.5"]}},
               {"id": "c", "mesh": "cube.off", "pose": {"translation": [3, 3, 5]}}]})", "t"), fixture("settle"));
  const SettleReport r3 = settle(ov);
  CHECK(r3.overlaps_at_start.size() == 1);
  CHECK(ov.stones[0].pose.translation.z == 3);   // left in place
  CHECK(ov.stones[1].pose.translation.z == Q("3.5"));
  CHECK(ov.stones[2].pose.translation.z == 0);
  CHECK(r3.fixpoint);
}

TEST_CASE("settle: --max-rounds reached is not a fixpoint", "[settle]") {
  Scene s = load("stack3_input.json");
  SettleOptions o;
  o.order = SettleOrder::input;
  o.max_rounds = 2;
  const SettleReport r = settle(s, o);
  CHECK_FALSE(r.fixpoint);
  CHECK(r.rounds == 2);
}

TEST_CASE("settle: random cube columns settle to exact drop 0 without overlap", "[settle][property]") {
  rc::prop("fixpoint, no overlap, idempotent", [] {
    const int n = *rc::gen::inRange(1, 5);
    std::string st;
    for (int i = 0; i < n; ++i) {
      // x offsets on a 1/8 grid or a binary64-read decimal nudge: exact touching and near misses
      const int gx = *rc::gen::inRange(-6, 7), gy = *rc::gen::inRange(-6, 7), gz = *rc::gen::inRange(0, 40);
      const bool nudge = *rc::gen::arbitrary<bool>();
      const std::string x = std::to_string(gx) + "/8" + std::string(nudge ? "" : "");
      const Rational xx = Rational(gx, 8) + (nudge ? Rational(1, 1000000007) : Rational(0));
      st += std::string(i ? "," : "") + "{\"id\": \"s" + std::to_string(i) + "\", \"mesh\": \"cube.off\", \"pose\": {\"translation\": [\"" +
            to_string(xx) + "\", \"" + to_string(Rational(gy, 8)) + "\", \"" + to_string(Rational(2 * i * 3 + gz, 4)) + "\"]}}";
    }
    Scene s = read_scene_json(parse_json_exact("{\"container\": {\"box\": {\"min\": [-2,-2,0], \"max\": [4,4,40]}}, \"stones\": [" + st + "]}", "p"),
                              fixture("settle"));
    // stones placed 3/2 apart in z before the random lift may overlap: the property holds either way
    const SettleReport r = settle(s);
    RC_ASSERT(r.fixpoint);
    for (std::size_t i = 0; i < s.stones.size(); ++i) {
      if (r.stones[i].overlapping) continue;
      Rational best = bounding_box(s.stones[i].placed).min.z;
      for (std::size_t j = 0; j < s.stones.size(); ++j)
        if (j != i)
          if (auto h = drop_against(s.stones[i].placed, s.stones[j].placed)) best = std::min(best, h->t);
      RC_ASSERT(best == 0);
      for (std::size_t j = i + 1; j < s.stones.size(); ++j)
        if (!r.stones[j].overlapping)
          RC_ASSERT(classify_pair(s.stones[i].placed, s.stones[j].placed).relation != PairRelation::overlap);
    }
    const std::string once = dump(scene_document(s));
    const SettleReport r2 = settle(s);
    RC_ASSERT(r2.rounds == 1u);
    RC_ASSERT(dump(scene_document(s)) == once);
  });
}
