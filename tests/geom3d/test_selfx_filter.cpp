// The fk filter of mesh-check's self-intersection pass (issue #12; docs/filtered_kernel.md §10).
// Oracles: hand-derived verdicts of small soups (coplanar slivers at a non-dyadic scale, a vertex
// exactly on a neighbour's edge, touching / overlapping / separated coplanar pairs, ulp-nudged
// binary64-read coordinates), and the same pass with the filter off (every pair decided by CGAL
// Epeck) on random near-degenerate soups.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <cstdio>

#include "packoracle/mesh_check.hpp"
#include "src/geom3d/selfx_filter.hpp"

using namespace packoracle;
using Pairs = std::vector<std::pair<long, long>>;

namespace {
Rational q(const char* s) { return parse_exact(s); }
// (x, y) lifted exactly into the plane z = 3/10 (flat) or z = 3/10 + x/3 + 7y/10 (tilted).
Point3 lift(const Rational& x, const Rational& y, bool tilted) {
  return {x, y, tilted ? Rational(3, 10) + x / 3 + Rational(7, 10) * y : Rational(3, 10)};
}
Mesh soup(const std::vector<std::pair<Rational, Rational>>& xy, const std::vector<std::array<std::uint32_t, 3>>& f,
          bool tilted) {
  Mesh m;
  for (const auto& [x, y] : xy) m.vertices.push_back(lift(x, y, tilted));
  m.faces = f;
  return m;
}
Pairs checked(const Mesh& m) {
  const Pairs p = self_intersecting_pairs(m);
  CHECK(p == selfx::pairs_unfiltered(m));  // second oracle: every pair decided by Epeck
  return p;
}
const Pairs kHit{{0, 1}}, kMiss{};
}  // namespace

TEST_CASE("selfx filter: coplanar edge neighbours overlapping by a 1e-25 sliver", "[mesh][selfx]") {
  // u v c and v u d share uv; d = u + (v − u)/2 moved 10^-25 towards c's side (same side: the CGAL
  // rule says intersecting) or away (opposite sides: not). In doubles d rounds to a point whose
  // floating orientation has the wrong sign: a filter without its bound answers "opposite".
  for (bool tilted : {false, true}) {
    const auto u = std::make_pair(q("0.1"), q("0.1")), v = std::make_pair(q("0.7"), q("0.3")),
               c = std::make_pair(q("0.3"), q("0.9"));
    const auto up = std::make_pair(q("0.4"), q("0.2000000000000000000000001"));
    const auto down = std::make_pair(q("0.4"), q("0.1999999999999999999999999"));
    CHECK(checked(soup({u, v, c, up}, {{0, 1, 2}, {1, 0, 3}}, tilted)) == kHit);
    CHECK(checked(soup({u, v, c, down}, {{0, 1, 2}, {1, 0, 3}}, tilted)) == kMiss);
  }
}

TEST_CASE("selfx filter: a vertex exactly on a neighbour's edge", "[mesh][selfx]") {
  // shared vertex s; t1 = (s, a1, a2) with a1 = s + 3/10 (b1 − s) on t2's edge s b1 (a T-junction:
  // touching along s a1 = intersecting); a1 moved 10^-20 to t1's side: t1 and t2 meet only at s.
  for (bool tilted : {false, true}) {
    const auto s = std::make_pair(q("0.1"), q("0.1")), b1 = std::make_pair(q("0.7"), q("0.3")),
               a2 = std::make_pair(q("0.2"), q("0.5")), b2 = std::make_pair(q("0.5"), q("-0.2"));
    const auto on = std::make_pair(q("0.28"), q("0.16")), off = std::make_pair(q("0.28"), q("0.16000000000000000001"));
    CHECK(checked(soup({s, on, a2, b1, b2}, {{0, 1, 2}, {0, 4, 3}}, tilted)) == kHit);
    CHECK(checked(soup({s, off, a2, b1, b2}, {{0, 1, 2}, {0, 4, 3}}, tilted)) == kMiss);
  }
}

TEST_CASE("selfx filter: coplanar pairs touching, overlapping, separated", "[mesh][selfx]") {
  // t1 = p0 p1 p2; t2 = q0 q1 q2 below the line p0 p1 except q0: q0 on the edge p0p1 (touching),
  // 10^-20 inside t1 (overlapping) or 10^-20 below it (separated). No shared vertex index.
  for (bool tilted : {false, true}) {
    const auto p0 = std::make_pair(q("0.1"), q("0.1")), p1 = std::make_pair(q("0.7"), q("0.3")),
               p2 = std::make_pair(q("0.3"), q("0.9")), q1 = std::make_pair(q("0.5"), q("-0.2")),
               q2 = std::make_pair(q("0.2"), q("-0.1"));
    const std::vector<std::array<std::uint32_t, 3>> f{{0, 1, 2}, {3, 4, 5}};
    CHECK(checked(soup({p0, p1, p2, {q("0.28"), q("0.16")}, q1, q2}, f, tilted)) == kHit);
    CHECK(checked(soup({p0, p1, p2, {q("0.28"), q("0.16000000000000000001")}, q1, q2}, f, tilted)) == kHit);
    CHECK(checked(soup({p0, p1, p2, {q("0.28"), q("0.15999999999999999999")}, q1, q2}, f, tilted)) == kMiss);
    // the same q0 on the edge, but t2 lifted 10^-20 out of the plane at q1, q2: still touching at q0
    Mesh m = soup({p0, p1, p2, {q("0.28"), q("0.16")}, q1, q2}, f, tilted);
    m.vertices[4].z += q("1e-20"), m.vertices[5].z -= q("3e-20");
    CHECK(checked(m) == kHit);
  }
}

TEST_CASE("selfx filter: ulp-nudged coordinates read as binary64", "[mesh][selfx]") {
  // u = (0,0,0), v = (1, 0.1, 0), c = (0, 1, 0); in binary64 0.05 = 0.1/2 exactly, so d = (0.5, 0.05)
  // is on uv; one ulp up is on c's side (intersecting), one ulp down is not.
  auto obj = [](double dy) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "v 0 0 0\nv 1 0.1 0\nv 0 1 0\nv 0.5 %.17g 0\nf 1 2 3\nf 2 1 4\n", dy);
    return read_mesh_text(buf, "obj", "nudge.obj", NumberModel::binary64);
  };
  CHECK(checked(obj(std::nextafter(0.05, 1.0))) == kHit);
  CHECK(checked(obj(std::nextafter(0.05, 0.0))) == kMiss);
  // a vertex of a non-adjacent triangle one ulp inside / outside the edge uv (x = 0.25: y = 0.025)
  auto obj2 = [](double y) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "v 0 0 0\nv 1 0.1 0\nv 0 1 0\nv 0.25 %.17g 0\nv 0.5 -1 0\nv 0.25 -1 0\nf 1 2 3\nf 4 5 6\n",
                  y);
    return read_mesh_text(buf, "obj", "nudge2.obj", NumberModel::binary64);
  };
  CHECK(checked(obj2(0.025)) == kHit);  // 0.025 = 0.1/4 in binary64: on the edge (touching)
  CHECK(checked(obj2(std::nextafter(0.025, 1.0))) == kHit);
  CHECK(checked(obj2(std::nextafter(0.025, 0.0))) == kMiss);
}

TEST_CASE("selfx filter answers the clear cases: subdivided planar patch", "[mesh][selfx]") {
  // a 6×6 grid of triangles in the tilted plane at a decimal scale: every pair is coplanar;
  // none intersects, and the filter decides all of them (no exact fallback)
  Mesh m;
  const int n = 6;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.push_back(lift(Rational(i, 10) + q("0.01"), Rational(j, 10) * q("1.3"), true));
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  CHECK(checked(m).empty());
  self_intersecting_pairs(m);
  CHECK(selfx::g_stats.candidates > 100);
  CHECK(selfx::g_stats.exact == 0);
}

namespace {
// near-degenerate soups: points of a random plane patch (decimal or binary64-rounded
// coordinates), some lifted off the plane by tiny amounts (exact zero, ±k·2^-j, ±1/1000000007)
Mesh random_soup() {
  const int npts = *rc::gen::inRange(4, 9), nf = *rc::gen::inRange(2, 8);
  const bool round64 = *rc::gen::inRange(0, 3) == 0;
  const Rational off = *rc::gen::element(Rational(0), Rational(1000000, 3), Rational(123456789, 1000));
  const Point3 e1{Rational(*rc::gen::inRange(1, 9), 10), Rational(*rc::gen::inRange(-5, 6), 7), Rational(*rc::gen::inRange(-5, 6), 10)};
  const Point3 e2{Rational(*rc::gen::inRange(-5, 6), 10), Rational(*rc::gen::inRange(1, 9), 10), Rational(*rc::gen::inRange(-5, 6), 3)};
  const Point3 n{Rational(1, 3), Rational(-1, 7), Rational(1)};
  Mesh m;
  for (int k = 0; k < npts; ++k) {
    const int i = *rc::gen::inRange(0, 5), j = *rc::gen::inRange(0, 5);
    auto tiny = []() -> Rational {
      switch (*rc::gen::inRange(0, 9)) {  // 0 in 5 of 9: exact contacts stay common
        case 1: {
          Rational u(1);
          mpq_div_2exp(u.get_mpq_t(), u.get_mpq_t(), static_cast<unsigned long>(*rc::gen::inRange(40, 70)));
          return *rc::gen::inRange(-3, 4) * u;
        }
        case 2: return Rational(*rc::gen::inRange(-3, 4), 1000000007);
        case 3: return Rational(*rc::gen::inRange(-3, 4)) / 4;
        case 4: return Rational(*rc::gen::inRange(-3, 4)) * parse_exact("1e-20");
        default: return Rational(0);
      }
    };
    const Rational eps = tiny(), di = tiny(), dj = tiny();  // off the plane; along the plane
    const Rational fi = i + di, fj = j + dj;
    Point3 p{off + fi * e1.x + fj * e2.x + eps * n.x, off + fi * e1.y + fj * e2.y + eps * n.y,
             fi * e1.z + fj * e2.z + eps * n.z};
    if (round64) p = {Rational(to_double(p.x)), Rational(to_double(p.y)), Rational(to_double(p.z))};
    m.vertices.push_back(p);
  }
  for (int k = 0; k < nf; ++k) {
    const auto a = static_cast<std::uint32_t>(*rc::gen::inRange(0, npts));
    const auto b = static_cast<std::uint32_t>(*rc::gen::inRange(0, npts));
    const auto c = static_cast<std::uint32_t>(*rc::gen::inRange(0, npts));
    m.faces.push_back({a, b, c});
  }
  return m;
}
}  // namespace

TEST_CASE("selfx filter = the unfiltered Epeck pass on near-degenerate soups", "[mesh][selfx][property]") {
  rc::prop("filtered pairs = unfiltered pairs", [] {
    const Mesh m = random_soup();
    RC_ASSERT(self_intersecting_pairs(m) == selfx::pairs_unfiltered(m));
  });
}
