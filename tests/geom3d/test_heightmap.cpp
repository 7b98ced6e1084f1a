// heightmap-check (§2.1, issue #4, part A): hand-computed exact profiles.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <optional>

#include "packoracle/heightmap_json.hpp"
#include "packoracle/mesh_check.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;

namespace {
Mesh fx(const std::string& name) { return read_mesh(fixture("geom3d/" + name)); }
std::string q(const Rational& x) { return to_string(x); }
const HeightCell* cell(const HeightmapReport& r, long i, long j) {
  for (const auto& c : r.cells)
    if (c.i == i && c.j == j) return &c;
  return nullptr;
}
}  // namespace

TEST_CASE("heightmap: unit cube is conservative at pitch 1 and 1/2", "[heightmap]") {
  for (const char* h : {"1", "1/2"}) {
    const HeightmapReport r = heightmap_check(fx("cube.obj"), parse_exact(h));
    CHECK(r.non_conservative == 0);
    CHECK(q(r.worst_deficit) == "0");
    for (const auto& c : r.cells) {
      CHECK(q(c.bottom) == "0");
      CHECK(q(c.top) == "1");
    }
  }
  CHECK(heightmap_check(fx("cube.obj"), parse_exact("1/2")).cells_with_solid == 4);
}

TEST_CASE("heightmap: tetrahedron z = 4 - x - y at pitch 1, hand-computed deficits", "[heightmap]") {
  const HeightmapReport r = heightmap_check(fx("tetra4.obj"), 1);
  CHECK(r.i_min == 0);
  CHECK(r.i_max == 3);
  CHECK(r.cells_with_solid == 13);  // 10 cells with i+j <= 3, 3 cells touching at a point
  CHECK(r.non_conservative == 12);
  CHECK(r.cells_without_sample == 3);
  CHECK(q(r.worst_deficit) == "1");
  const HeightCell* c11 = cell(r, 1, 1);
  REQUIRE(c11);
  CHECK(q(c11->top) == "2");          // at the corner (1,1)
  CHECK(q(*c11->sampled_top) == "4/3");  // the centroid of the sloped face
  CHECK(q(c11->deficit) == "2/3");
  const HeightCell* c00 = cell(r, 0, 0);
  REQUIRE(c00);
  CHECK(c00->conservative());
  CHECK(q(c00->top) == "4");
  const HeightCell* c22 = cell(r, 2, 2);  // meets the solid only at the point (2,2,0)
  REQUIRE(c22);
  CHECK_FALSE(c22->sampled_bottom);
  CHECK(q(c22->bottom) == "0");
  CHECK(q(c22->top) == "0");
  const HeightCell* c20 = cell(r, 2, 0);
  REQUIRE(c20);
  CHECK(q(c20->top) == "2");
  CHECK(q(*c20->sampled_top) == "1");  // the cell centre (5/2,1/2) on the sloped face
  CHECK(q(c20->deficit) == "1");
}

TEST_CASE("heightmap: the same tetrahedron upside down has bottom deficits", "[heightmap]") {
  const Mesh m = transformed(fx("tetra4.obj"), quaternion_to_matrix(0, 1, 0, 0), {0, 0, 0});  // y,z -> -y,-z
  const HeightmapReport r = heightmap_check(m, 1);
  CHECK(r.non_conservative == 12);
  CHECK(q(r.worst_deficit) == "1");
  const HeightCell* c = cell(r, 1, -2);  // image of cell (1,1)
  REQUIRE(c);
  CHECK(q(c->bottom) == "-2");
  CHECK(q(*c->sampled_bottom) == "-4/3");
  CHECK(q(c->deficit) == "2/3");
  const OrderedJson j = to_json(r);
  CHECK(j["non_conservative"] == 12);
  CHECK(heightmap_svg(r).find("<svg") == 0);
}

// Independent oracle (issue #14): for a CONVEX solid P, the z-extremes of P ∩ (closed cell × R)
// are attained at vertices of that polytope, i.e. at points where 3 of the planes {P's face planes,
// the 4 cell walls} meet and every constraint holds. Enumerated by Cramer's rule; no clipping.
namespace {
struct Plane {
  Rational a, b, c, d;  // a x + b y + c z <= d
};
std::optional<std::pair<Rational, Rational>> column_range_brute(const std::vector<Plane>& solid, const Rational& x0,
                                                                const Rational& x1, const Rational& y0,
                                                                const Rational& y1) {
  std::vector<Plane> all = solid;
  all.push_back({-1, 0, 0, -x0});
  all.push_back({1, 0, 0, x1});
  all.push_back({0, -1, 0, -y0});
  all.push_back({0, 1, 0, y1});
  std::optional<std::pair<Rational, Rational>> out;
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Plane &p = all[i], &q = all[j], &r = all[k];
        auto det = [](const Rational& a1, const Rational& b1, const Rational& c1, const Rational& a2, const Rational& b2,
                      const Rational& c2, const Rational& a3, const Rational& b3, const Rational& c3) {
          return Rational(a1 * (b2 * c3 - b3 * c2) - b1 * (a2 * c3 - a3 * c2) + c1 * (a2 * b3 - a3 * b2));
        };
        const Rational D = det(p.a, p.b, p.c, q.a, q.b, q.c, r.a, r.b, r.c);
        if (sgn(D) == 0) continue;
        const Rational x = det(p.d, p.b, p.c, q.d, q.b, q.c, r.d, r.b, r.c) / D;
        const Rational y = det(p.a, p.d, p.c, q.a, q.d, q.c, r.a, r.d, r.c) / D;
        const Rational z = det(p.a, p.b, p.d, q.a, q.b, q.d, r.a, r.b, r.d) / D;
        bool feasible = true;
        for (const Plane& h : all) feasible = feasible && h.a * x + h.b * y + h.c * z <= h.d;
        if (!feasible) continue;
        if (!out) out = std::make_pair(z, z);
        out->first = std::min(out->first, z), out->second = std::max(out->second, z);
      }
  return out;
}
std::vector<Plane> planes_of(const Mesh& m) {  // outward faces of a convex mesh
  std::vector<Plane> out;
  for (const auto& f : m.faces) {
    const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const Rational ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
    const Rational nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    out.push_back({nx, ny, nz, nx * a.x + ny * a.y + nz * a.z});
  }
  return out;
}
long floor_div(const Rational& x) {  // ⌊x⌋ for the small values used here
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  return f.get_si();
}
}  // namespace

TEST_CASE("property: exact column profile equals a brute-force vertex enumeration (rotated tetrahedra)",
          "[property][heightmap]") {
  const Mesh tetra = read_mesh(fixture("geom3d/tetra4.obj"));
  rc::prop("B, T and the set of cells met agree with the brute force", [&tetra] {
    const int w = *rc::gen::inRange(-5, 6), x = *rc::gen::inRange(-5, 6), y = *rc::gen::inRange(-5, 6),
              z = *rc::gen::inRange(-5, 6);
    RC_PRE(w != 0 || x != 0 || y != 0 || z != 0);
    const Rational h = Rational(*rc::gen::inRange(1, 9)) / 4;
    const Rational tx = Rational(*rc::gen::inRange(-7, 8)) / 3;
    const Mesh m = transformed(tetra, quaternion_to_matrix(w, x, y, z), {tx, Rational(1) / 7, 0});
    const HeightmapReport r = heightmap_check(m, h);
    const std::vector<Plane> P = planes_of(m);
    Rational xmin = m.vertices[0].x, xmax = xmin, ymin = m.vertices[0].y, ymax = ymin;
    for (const Point3& v : m.vertices)
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    // the grid covers [⌊min/h⌋, ⌈max/h⌉) per axis (docs/geom3d.md): cells beyond it are not listed
    const long i0 = floor_div(xmin / h), i1 = std::max(i0, -floor_div(-xmax / h) - 1);
    const long j0 = floor_div(ymin / h), j1 = std::max(j0, -floor_div(-ymax / h) - 1);
    RC_ASSERT(r.i_min == i0);
    RC_ASSERT(r.i_max == i1);
    std::size_t met = 0;
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const auto brute = column_range_brute(P, i * h, (i + 1) * h, j * h, (j + 1) * h);
        const HeightCell* c = cell(r, i, j);
        if (!brute) {
          RC_ASSERT(c == nullptr);
          continue;
        }
        ++met;
        RC_ASSERT(c != nullptr);
        RC_ASSERT(c->bottom == brute->first);
        RC_ASSERT(c->top == brute->second);
      }
    RC_ASSERT(met == r.cells.size());
  });
}
