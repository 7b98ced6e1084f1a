// packoracle/predicates.hpp — exact 2D predicates on validated polygons (§1.1–1.2).
// Number model: exact rationals; a floating-point filter only short-cuts a sign it can prove,
// otherwise the sign is computed in GMP. Vocabulary (design card): `interiors_overlap` (interiors
// meet: a positive-area intersection), `touch` (closed sets meet but interiors do not), and
// `clearance2` (exact squared Euclidean distance between the closed sets).
#pragma once
#include <optional>

#include "packoracle/shape.hpp"

namespace packoracle {

// Sign of the determinant |b−a, c−a|: +1 left turn, −1 right turn, 0 collinear.
int orientation(const Point2& a, const Point2& b, const Point2& c);

enum class Location { outside, boundary, inside };
Location locate(const Point2& p, const Ring& ring);        // ring of either orientation
Location locate(const Point2& p, const Polygon& polygon);  // closed region outer minus holes

// If the interiors of A and B meet, returns a witness: an exact point strictly inside both.
// Direct method (no Minkowski sums): proper edge crossings, boundary pieces of one polygon in the
// interior of the other, and same-side collinear edges — the independent check for the NFP (§1.2).
std::optional<Point2> interiors_overlap(const Polygon& a, const Polygon& b);
// The closed sets meet and the interiors do not.
bool touch(const Polygon& a, const Polygon& b);
// Closed sets meet at all.
bool intersects(const Polygon& a, const Polygon& b);
// Exact squared distance between the closed sets (0 when they meet).
Rational clearance2(const Polygon& a, const Polygon& b);
// Exact squared distance from a point to a segment, and between two segments (0 if they meet).
Rational squared_distance(const Point2& p, const Point2& s0, const Point2& s1);
Rational squared_distance(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1);
// True when the two closed segments share at least one point.
bool segments_intersect(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1);
// True when they cross at a single point interior to both (a transversal crossing).
bool segments_cross_properly(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1);
// p on the closed segment [s0, s1].
bool on_segment(const Point2& p, const Point2& s0, const Point2& s1);

// Convex hull of a point set (Andrew's monotone chain, exact): CCW, collinear points dropped.
// Fewer than 3 distinct points, or all collinear: the distinct extreme points (0, 1 or 2 of them).
Ring convex_hull(std::vector<Point2> points);

// An exact point strictly inside a validated polygon (holes respected); no iteration cap, so thin
// needles and slivers of any size get one (issue #14 item 7).
Point2 interior_point(const Polygon& p);

// B ⊆ A as closed sets (B inside A, touching allowed).
bool contains(const Polygon& a, const Polygon& b);

}  // namespace packoracle
