// make_polygon's filtered ring validation (issue #12 goal B: fk area sign, sweep over outward fk
// boxes, fk side tests before the exact ones) against a brute force written here: every pair of
// edges tested with exact GMP determinants, no sweep, no filter. Same outcome (error code, vertex
// and message, or the same oriented ring) on generated rings with the hard cases: many collinear
// and touching vertices (small grid), offsets 10^6 and 2^40, ±1 ulp binary64 nudges, ±10^-30
// nudges (below the filter's resolution), thirds (not dyadic).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/shape.hpp"

using namespace packoracle;

namespace {

Rational det(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
bool within(const Point2& p, const Point2& s0, const Point2& s1) {
  return std::min(s0.x, s1.x) <= p.x && p.x <= std::max(s0.x, s1.x) && std::min(s0.y, s1.y) <= p.y &&
         p.y <= std::max(s0.y, s1.y);
}
// closed segments share a point
bool meet(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  const int o1 = sgn(det(a0, a1, b0)), o2 = sgn(det(a0, a1, b1)), o3 = sgn(det(b0, b1, a0)), o4 = sgn(det(b0, b1, a1));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(b0, a0, a1)) || (o2 == 0 && within(b1, a0, a1)) || (o3 == 0 && within(a0, b0, b1)) ||
         (o4 == 0 && within(a1, b0, b1));
}
std::string pt(const Point2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

// "ok <ring>" or "<code> <vertex> <message>", by brute force.
std::string expected(const Ring& given) {
  Ring r;
  std::vector<long> src;
  for (size_t i = 0; i < given.size(); ++i)
    if (r.empty() || r.back() != given[i]) r.push_back(given[i]), src.push_back(static_cast<long>(i));
  while (r.size() > 1 && r.front() == r.back()) r.pop_back(), src.pop_back();
  const size_t n = r.size();
  if (n < 3) return "too_few_vertices - outer ring has " + std::to_string(n) + " distinct vertices (at least 3 needed)";
  Rational a2 = 0;
  for (size_t i = 0; i < n; ++i) a2 += r[i].x * r[(i + 1) % n].y - r[i].y * r[(i + 1) % n].x;
  if (a2 == 0) return "zero_area - outer ring encloses zero area";
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      const Point2 &a0 = r[a], &a1 = r[(a + 1) % n], &b0 = r[b], &b1 = r[(b + 1) % n];
      bool bad;
      if (b == a + 1) bad = sgn(det(a0, a1, b1)) == 0 && (a0.x - a1.x) * (b1.x - a1.x) + (a0.y - a1.y) * (b1.y - a1.y) > 0;
      else if (a == 0 && b == n - 1) bad = sgn(det(a1, a0, b0)) == 0 && (a1.x - a0.x) * (b0.x - a0.x) + (a1.y - a0.y) * (b0.y - a0.y) > 0;
      else bad = meet(a0, a1, b0, b1);
      if (bad)
        return "self_intersection " + std::to_string(src[a]) + " outer ring: edge " + std::to_string(src[a]) + " " + pt(a0) +
               "-" + pt(a1) + " meets edge " + std::to_string(src[b]) + " " + pt(b0) + "-" + pt(b1);
    }
  if (a2 < 0) std::reverse(r.begin(), r.end());
  std::string s = "ok";
  for (const Point2& p : r) s += " " + pt(p);
  return s;
}

std::string actual(const Ring& given) {
  try {
    const Polygon p = make_polygon(given, {});
    std::string s = "ok";
    for (const Point2& q : p.outer) s += " " + pt(q);
    return s;
  } catch (const Error& e) {
    return std::string(to_string(e.code())) + " " + (e.vertex() ? std::to_string(*e.vertex()) : "-") + " " + e.message();
  }
}

// one coordinate: offset + small integer, nudged
Rational coordinate(const Rational& offset, int k) {
  Rational v = offset + k;
  switch (*rc::gen::inRange(0, 8)) {
    case 0: v = Rational(std::nextafter(v.get_d(), 1e300)); break;   // +1 ulp (v is a double)
    case 1: v = Rational(std::nextafter(v.get_d(), -1e300)); break;  // -1 ulp
    case 2: v += parse_exact("1e-30"); break;
    case 3: v -= parse_exact("1e-30"); break;
    case 4: v += Rational(1, 3); break;
    default: break;  // unchanged: collinear and touching vertices on the grid
  }
  return v;
}

Ring gen_ring() {
  const Rational offset = *rc::gen::element(Rational(0), Rational(1000000), Rational(1099511627776));
  const int n = *rc::gen::inRange(3, 9);
  Ring r;
  if (*rc::gen::inRange(0, 2) == 0) {  // random grid points: mostly self-intersecting
    for (int i = 0; i < n; ++i) r.push_back({coordinate(offset, *rc::gen::inRange(0, 5)), coordinate(offset, *rc::gen::inRange(0, 5))});
  } else {  // star-shaped around (offset + 2, offset + 2): mostly simple, some collinear / touching
    std::vector<std::pair<double, Point2>> pts;
    for (int i = 0; i < n; ++i) {
      const int x = *rc::gen::inRange(0, 5), y = *rc::gen::inRange(0, 5);
      pts.push_back({std::atan2(y - 2.0, x - 2.0), {coordinate(offset, x), coordinate(offset, y)}});
    }
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& p : pts) r.push_back(p.second);
    if (*rc::gen::inRange(0, 2) == 0) std::reverse(r.begin(), r.end());  // clockwise
  }
  if (*rc::gen::inRange(0, 4) == 0) r.push_back(r.front());  // closing copy
  return r;
}

}  // namespace

TEST_CASE("make_polygon: filtered validation = brute-force exact validation", "[property][shape]") {
  int ok = 0, bad = 0;
  rc::prop("same error, vertex and message, or the same oriented ring", [&] {
    const Ring r = gen_ring();
    const std::string want = expected(r);
    (want.rfind("ok", 0) == 0 ? ok : bad)++;
    RC_ASSERT(actual(r) == want);
  });
  INFO("simple " << ok << ", refused " << bad);
  // the generator reaches both outcomes (about half each); relative to the cases run, since the
  // sanitized runs use 15 cases (docs/robustness.md)
  CHECK((ok > 0 && ok * 10 >= ok + bad));
  CHECK((bad > 0 && bad * 10 >= ok + bad));
}

TEST_CASE("make_polygon: a 1e-30 fold and a 1-ulp touch are decided exactly", "[shape]") {
  // the spike tip is 10^-30 beside the line: no fold (the filter cannot tell, exact decides)
  const Point2 tip{Rational(4), Rational(2) + parse_exact("1e-30")};
  CHECK(actual({{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(4), Rational(4)}, tip, {Rational(0), Rational(4)}}) ==
        expected({{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(4), Rational(4)}, tip, {Rational(0), Rational(4)}}));
  // a vertex exactly on an edge at a 10^6 offset (pinch), and one 1 ulp off it (simple)
  const Rational o(1000000);
  const Ring pinch{{o, o}, {o + 4, o}, {o + 2, o + 2}, {o + 4, o + 4}, {o, o + 4}, {o + 2, o + 2}};
  CHECK(actual(pinch).rfind("self_intersection", 0) == 0);
  const Ring near{{o, o}, {o + 4, o}, {Rational(std::nextafter(1000002.0, 0.0)), o + 2}, {o + 4, o + 4}, {o, o + 4}, {o + 2, o + 2}};
  CHECK(actual(near) == expected(near));
}
