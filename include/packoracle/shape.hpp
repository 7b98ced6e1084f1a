// packoracle/shape.hpp — the 2D shape model (§1.1): a polygon with holes, exact vertices.
// Number model: exact rationals (packoracle::Rational). After validation the outer ring is
// counter-clockwise and every hole clockwise, so a shape's interior is always LEFT of its directed
// edges; rings are stored without a closing duplicate vertex.
#pragma once
#include <optional>
#include <vector>

#include "packoracle/rational.hpp"

namespace packoracle {

struct Point2 {
  Rational x, y;
  friend bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Point2& a, const Point2& b) { return !(a == b); }
  // lexicographic (y, then x): the bottom-left order of §1.5
  friend bool bottom_left_less(const Point2& a, const Point2& b) {
    return a.y < b.y || (a.y == b.y && a.x < b.x);
  }
};
// lexicographic (x, then y): the one canonical point order (sorting, dedupe, segment ends)
inline bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
using Ring = std::vector<Point2>;

struct Polygon {
  Ring outer;                // CCW after validation
  std::vector<Ring> holes;   // each CW after validation
};

struct Box2 {
  Point2 min, max;
};

// Validates and normalises (§1.1). Drops a closing duplicate and consecutive duplicates (they do
// not change the point set); normalises orientation; never repairs anything else. Errors name
// `item` and the vertex index in the ring as given (holes: vertex index within that hole, and the
// message names the hole). Throws Error(too_few_vertices | zero_area | self_intersection |
// hole_outside | hole_crossing).
Polygon make_polygon(Ring outer, std::vector<Ring> holes, std::optional<long> item = std::nullopt);

// Twice the signed area of a ring (positive for CCW).
Rational twice_signed_area(const Ring& ring);
// Area of the closed region (outer minus holes) of a validated polygon.
Rational area(const Polygon& p);
Box2 bounding_box(const Polygon& p);
Box2 bounding_box(const Ring& r);

// Placement transform (§1.1): p ↦ R·p + t. Quarter turns (k·90°, counter-clockwise) are exact.
Polygon translated(const Polygon& p, const Point2& t);
Polygon rotated_quarter_turns(const Polygon& p, int k);
// Rotation by an exact rational (cos, sin) pair with cos²+sin² = 1 (checked; throws
// invalid_argument otherwise). Orientation is preserved.
Polygon rotated(const Polygon& p, const Rational& cos_t, const Rational& sin_t);
// Point reflection −B, used by NFP(A,B) = A ⊕ (−B) (§1.2).
Polygon reflected(const Polygon& p);

}  // namespace packoracle
