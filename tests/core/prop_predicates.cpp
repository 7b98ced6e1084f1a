// Properties: the direct exact predicates agree with exact Boolean areas (two independent exact
// methods, §1.2). Inputs are star-shaped integer polygons (many collinear and touching cases) and
// translations on a half-integer grid, so boundaries, vertices and exact contacts are hit often.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/booleans.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;

namespace {
const int kDirs[16][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                          {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};

// A star-shaped polygon around (cx, cy): one vertex per chosen direction, radius 1..3. Optionally a
// small square hole at the centre (kept only when valid).
rc::Gen<Polygon> gen_polygon() {
  return rc::gen::exec([] {
    const int cx = *rc::gen::inRange(-2, 3), cy = *rc::gen::inRange(-2, 3);
    Ring ring;
    for (int d = 0; d < 16; ++d) {
      if (d % 4 != 0 && !*rc::gen::arbitrary<bool>()) continue;  // keep the 4 axis directions
      const int r = *rc::gen::inRange(1, 4);
      ring.push_back({Rational(cx + r * kDirs[d][0]), Rational(cy + r * kDirs[d][1])});
    }
    std::vector<Ring> holes;
    if (*rc::gen::inRange(0, 3) == 0) {
      const Rational h(1, 2);
      holes.push_back({{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}});
    }
    try {
      return make_polygon(ring, holes);
    } catch (const Error&) {
      return make_polygon(ring, {});
    }
  });
}

rc::Gen<Point2> gen_offset() {
  return rc::gen::exec([] {
    Point2 p{Rational(*rc::gen::inRange(-12, 13), 2), Rational(*rc::gen::inRange(-12, 13), 2)};
    p.x.canonicalize();  // mpq_class(p, q) is not reduced by itself
    p.y.canonicalize();
    return p;
  });
}
}  // namespace

TEST_CASE("property: interiors_overlap <=> exact intersection area > 0", "[property]") {
  rc::prop("overlap", [] {
    const Polygon a = *gen_polygon();
    const Polygon b = translated(*gen_polygon(), *gen_offset());
    const auto w = interiors_overlap(a, b);
    const Rational area_ab = intersection_area(a, b);
    RC_ASSERT(bool(w) == (area_ab > 0));
    if (w) {
      RC_ASSERT(locate(*w, a) == Location::inside);
      RC_ASSERT(locate(*w, b) == Location::inside);
    }
    // symmetric
    RC_ASSERT(bool(interiors_overlap(b, a)) == bool(w));
    // touch is "meet but no overlap"
    RC_ASSERT(touch(a, b) == (intersects(a, b) && !w));
    // clearance 0 iff the closed sets meet
    RC_ASSERT((clearance2(a, b) == 0) == intersects(a, b));
  });
}

TEST_CASE("property: contains <=> area(B minus A) == 0", "[property]") {
  rc::prop("contains", [] {
    const Polygon a = *gen_polygon();
    const Polygon b = translated(*gen_polygon(), *gen_offset());
    RC_ASSERT(contains(a, b) == difference({b}, {a}).empty());
  });
}
