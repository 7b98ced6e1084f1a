// The float pair filter of certify3d (issue #12; docs/filtered_kernel.md §9): whenever it answers,
// its answer is the relation of the exact corefinement path (classify_pair, CGAL Epeck), on
// generators that reach exact touching, ulp nudges, binary64-read and decimal shifts, rotated
// solids and large offsets; and it does answer on clear cases.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "packoracle/certify3d.hpp"
#include "packoracle/scene3d.hpp"
#include "src/pack3d/pair_filter.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;

namespace {
Mesh moved(const Mesh& m, const Matrix3& r, const Point3& t) { return transformed(m, r, t); }
Matrix3 identity() {
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = i == j ? 1 : 0;
  return r;
}
detail3d::FilterVerdict verdict(const Mesh& a, const Mesh& b) {
  return detail3d::filter_pair(a, detail3d::filter_mesh(a), b, detail3d::filter_mesh(b));
}
PairRelation as_relation(detail3d::FilterVerdict v) {
  return v == detail3d::FilterVerdict::separate ? PairRelation::separate : PairRelation::overlap;
}
// A shift component near the contact distance d: exact d, d ± k·2^-j (ulp nudges), a binary64
// value read as is, or a decimal (non-dyadic) value.
Rational near(const Rational& d) {
  switch (*rc::gen::inRange(0, 5)) {
    case 0: return d;
    case 1: {
      Rational u(1);
      mpq_div_2exp(u.get_mpq_t(), u.get_mpq_t(), static_cast<unsigned long>(*rc::gen::inRange(20, 70)));
      return d + *rc::gen::inRange(-3, 4) * u;
    }
    case 2: return Rational(std::nextafter(d.get_d(), *rc::gen::arbitrary<bool>() ? 10.0 : -10.0));
    case 3: return d + Rational(*rc::gen::inRange(-9, 10), 1000000007);
    default: return Rational(*rc::gen::inRange(-30, 31), 10) + d;
  }
}
Point3 frame_offset() {
  switch (*rc::gen::inRange(0, 4)) {
    case 0: return {0, 0, 0};
    case 1: return {Rational(1000000000, 3), Rational(-7, 1), Rational(1, 7)};  // large, non-dyadic
    case 2: return {Rational(1e15), Rational(1e15), Rational(-1e15)};           // the input limit
    default: return {Rational(0.1), Rational(0.2), Rational(0.3)};              // binary64-read
  }
}
}  // namespace

TEST_CASE("property: the pair filter agrees with the exact classifier whenever it answers", "[property][certify3d]") {
  const Mesh cube = read_mesh(fixture("scene3d/cube.off"));
  const Mesh tetra = read_mesh(fixture("scene3d/tetra.off"));
  rc::prop("cube against a shifted (rotated) cube or tetrahedron near contact", [&] {
    const int rotate = *rc::gen::inRange(0, 3);  // 0: none, 1: both solids (exact contact in a rotated frame), 2: b only
    Matrix3 r = identity();
    if (rotate) {
      const int w = *rc::gen::inRange(1, 6), x = *rc::gen::inRange(-3, 4), y = *rc::gen::inRange(-3, 4), z = *rc::gen::inRange(-3, 4);
      r = quaternion_to_matrix(w, x, y, z);
    }
    const Mesh& other = *rc::gen::arbitrary<bool>() ? cube : tetra;
    const Point3 o = frame_offset();
    const int axis = *rc::gen::inRange(0, 3);
    Rational s[3] = {near(Rational(*rc::gen::inRange(-1, 2), 2)), near(Rational(*rc::gen::inRange(-1, 2), 2)),
                     near(Rational(*rc::gen::inRange(-1, 2), 2))};
    s[axis] = near(*rc::gen::arbitrary<bool>() ? Rational(1) : Rational(-1));  // face contact distance
    const Point3 rs = rotate == 1 ? apply(r, {0, 0, 0}, {s[0], s[1], s[2]}) : Point3{s[0], s[1], s[2]};
    const Mesh a = moved(cube, rotate == 1 ? r : identity(), o);
    const Mesh b = moved(moved(other, r, {0, 0, 0}), identity(), {o.x + rs.x, o.y + rs.y, o.z + rs.z});
    const detail3d::FilterVerdict v = verdict(a, b);
    RC_TAG(v == detail3d::FilterVerdict::unknown ? "unknown" : "answered");
    if (v == detail3d::FilterVerdict::unknown) return;
    RC_ASSERT(as_relation(v) == classify_pair(a, b).relation);
  });
}

TEST_CASE("pair filter: clear cases are answered, exact contact is left to the exact path", "[certify3d]") {
  const Mesh cube = read_mesh(fixture("scene3d/cube.off"));
  const Matrix3 id = identity();
  const Point3 big{Rational(1000000000, 3), 0, Rational(1, 7)};
  for (const Point3& o : {Point3{0, 0, 0}, big}) {
    const Mesh a = moved(cube, id, o);
    auto at = [&](const Rational& dx, const Rational& dy) { return moved(cube, id, {o.x + dx, o.y + dy, o.z}); };
    CHECK(verdict(a, at(Rational(11, 10), Rational(1, 3))) == detail3d::FilterVerdict::separate);
    CHECK(verdict(a, at(Rational(9, 10), Rational(1, 3))) == detail3d::FilterVerdict::overlap);
    CHECK(verdict(a, at(1, Rational(1, 3))) == detail3d::FilterVerdict::unknown);  // face to face: touching
    CHECK(pair_relation(a, at(1, Rational(1, 3))) == PairRelation::touching);
    CHECK(pair_relation(a, at(Rational(11, 10), 0)) == PairRelation::separate);
    // a unit cube around a small one: surfaces disjoint, the shell test cannot prove "outside"
    Mesh small = transformed(cube, {{{Rational(1, 4), 0, 0}, {0, Rational(1, 4), 0}, {0, 0, Rational(1, 4)}}},
                             {o.x + Rational(1, 3), o.y + Rational(1, 3), o.z + Rational(1, 3)});
    CHECK(verdict(a, small) == detail3d::FilterVerdict::unknown);
    CHECK(pair_relation(a, small) == PairRelation::overlap);
  }
}
