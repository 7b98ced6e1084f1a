// Mesh reader, validity and exact mass properties (issue #4, part A): constructed exact cases.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check_json.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::fixture;
using packoracle::test::Q;

namespace {
Mesh fx(const std::string& name) { return read_mesh(fixture("geom3d/" + name)); }
ErrorCode code_of(const std::string& name, bool simple = false) {
  MeshCheckOptions o;
  o.require_simple = simple;
  const MeshReport r = check_mesh(fx(name), o);
  REQUIRE_FALSE(r.valid);
  REQUIRE(r.error);
  return r.error->code();
}
std::string q(const Rational& x) { return to_string(x); }
Mesh soup(std::vector<Point3> v, std::vector<std::array<std::uint32_t, 3>> f) { return Mesh{std::move(v), std::move(f)}; }
Point3 P(const char* x, const char* y, const char* z) { return {Q(x), Q(y), Q(z)}; }
}  // namespace

TEST_CASE("unit cube: volume 1, centre of mass (1/2,1/2,1/2), bbox, valid", "[mesh]") {
  const Mesh m = fx("cube.obj");
  CHECK(m.vertices.size() == 8);
  CHECK(m.faces.size() == 12);
  CHECK(q(mesh_volume(m)) == "1");
  const Point3 c = center_of_mass(m);
  CHECK(q(c.x) == "1/2");
  CHECK(q(c.y) == "1/2");
  CHECK(q(c.z) == "1/2");
  const MeshReport r = check_mesh(m);
  CHECK(r.valid);
  CHECK(r.closed);
  CHECK(r.manifold);
  CHECK(r.oriented);
  CHECK(r.outward);
  CHECK(r.components == 1);
  CHECK(r.genus == std::optional<long>(0));
  CHECK(r.euler_characteristic == 2);
  CHECK(r.edges == 18);
  CHECK(r.self_intersections == 0);
  CHECK(q(r.bbox.max.x) == "1");
  CHECK(q(r.bbox.min.z) == "0");
  const OrderedJson j = to_json(r);
  CHECK(j["valid"] == true);
  CHECK(j["volume"] == "1");
  CHECK(j["center_of_mass"] == OrderedJson::array({"1/2", "1/2", "1/2"}));
  CHECK(j["bbox"]["max"] == OrderedJson::array({"1", "1", "1"}));
  CHECK_NOTHROW(require_valid_solid(m, 0));
}

TEST_CASE("tetrahedron volume 1/6 in OFF, PLY and STL", "[mesh]") {
  for (const char* name : {"tetra.off", "tetra.ply", "tetra.stl"}) {
    INFO(name);
    const Mesh m = fx(name);
    CHECK(m.vertices.size() == 4);
    CHECK(m.faces.size() == 4);
    CHECK(q(mesh_volume(m)) == "1/6");
    const Point3 c = center_of_mass(m);
    CHECK(q(c.x) == "1/4");
    CHECK(check_mesh(m).valid);
  }
}

TEST_CASE("OBJ with vt/vn, f a/b/c forms, quads, g, o, mtllib: decimal 0.1 read exactly", "[mesh]") {
  const Mesh m = fx("cube_forms.obj");
  CHECK(m.faces.size() == 12);  // six planar convex quads, fan-triangulated
  CHECK(q(m.vertices[7].x) == "1/10");
  CHECK(q(mesh_volume(m)) == "1/1000");
  CHECK(check_mesh(m).valid);
}

TEST_CASE("reader errors name the line", "[mesh]") {
  auto msg = [](const std::string& name) {
    try {
      read_mesh(fixture("geom3d/" + name));
    } catch (const Error& e) {
      return std::string(to_string(e.code())) + ": " + e.message();
    }
    return std::string("no error");
  };
  CHECK_THAT(msg("bad_index.obj"), Catch::Contains("mesh_syntax") && Catch::Contains("bad_index.obj:5:"));
  CHECK_THAT(msg("bad_number.obj"), Catch::Contains("bad_number") && Catch::Contains("bad_number.obj:2:"));
  CHECK_THAT(msg("nonplanar_quad.obj"), Catch::Contains("non-planar"));
  CHECK_THROWS_AS(read_mesh_text("v 0 0 0\nl 1 2\n", "obj", "t", NumberModel::decimal), Error);
  CHECK_THROWS_AS(read_mesh("x.3ds"), Error);
  // binary32 model: 0.1 becomes the float nearest to 1/10
  const Mesh b = read_mesh_text("v 0.1 0 0\n", "obj", "t", NumberModel::binary32);
  CHECK(q(b.vertices[0].x) == "13421773/134217728");
}

TEST_CASE("write OFF/OBJ round-trips exactly, p/q where no decimal exists", "[mesh]") {
  Mesh m = fx("tetra.off");
  m.vertices[3].z = Q("1/3");
  m.vertices[1].x = Q("-0.125");
  const std::string off = off_text(m), obj = obj_text(m);
  CHECK_THAT(off, Catch::Contains("1/3") && Catch::Contains("-0.125"));
  for (const Mesh& back : {read_mesh_text(off, "off", "o", NumberModel::decimal),
                           read_mesh_text(obj, "obj", "o", NumberModel::decimal)}) {
    CHECK(back.vertices == m.vertices);
    CHECK(back.faces == m.faces);
  }
}

TEST_CASE("broken constructed meshes get their typed error naming faces/edges", "[mesh]") {
  CHECK(code_of("cube_inverted.obj") == ErrorCode::mesh_inward_orientation);
  {
    const MeshReport r = check_mesh(fx("open_box.obj"));
    REQUIRE(r.error);
    CHECK(r.error->code() == ErrorCode::mesh_open);
    CHECK(r.boundary_edges == 4);
    CHECK_THAT(r.error->message(), Catch::Contains("boundary edge (4, 5)"));
    CHECK(r.error->item() == std::optional<long>(3));
    CHECK(r.genus == std::nullopt);
  }
  {
    const MeshReport r = check_mesh(fx("two_cubes_edge.obj"));
    REQUIRE(r.error);
    CHECK(r.error->code() == ErrorCode::mesh_non_manifold);
    CHECK(r.nonmanifold_edges == 1);
    CHECK_THAT(r.error->message(), Catch::Contains("edge (3, 7) has 4 faces"));
  }
  {
    const MeshReport r = check_mesh(fx("two_cubes_overlap.obj"));
    REQUIRE(r.error);
    CHECK(r.error->code() == ErrorCode::mesh_self_intersection);
    CHECK(r.self_intersections > 0);
    CHECK(r.self_intersections == r.self_intersections_nonadjacent);
  }
  CHECK(code_of("cube_degenerate.obj") == ErrorCode::mesh_degenerate_face);
  CHECK(code_of("nested_outward.obj") == ErrorCode::mesh_inward_orientation);
  CHECK_THROWS_AS(require_valid_solid(fx("open_box.obj"), 7), Error);
  try {
    require_valid_solid(fx("open_box.obj"), 7);
  } catch (const Error& e) {
    CHECK(e.item() == std::optional<long>(7));
    CHECK(e.code() == ErrorCode::mesh_open);
  }
}

TEST_CASE("cavity shells, components, unused vertices: default vs --require-simple", "[mesh]") {
  const MeshReport cav = check_mesh(fx("cube_with_cavity.obj"));
  CHECK(cav.valid);
  CHECK(cav.components == 2);
  CHECK(cav.cavities == 1);
  CHECK(q(cav.volume) == "26");
  CHECK(code_of("cube_with_cavity.obj", true) == ErrorCode::mesh_multiple_components);
  const MeshReport apart = check_mesh(fx("two_cubes_apart.obj"));
  CHECK(apart.valid);
  CHECK(apart.components == 2);
  CHECK(apart.cavities == 0);
  const MeshReport unused = check_mesh(fx("cube_unused_vertex.obj"));
  CHECK(unused.valid);
  CHECK(unused.unused_vertices == 1);
  CHECK(unused.first_unused_vertices == std::vector<long>{8});
  CHECK(q(unused.bbox.max.x) == "1");  // the unused vertex (5,5,5) is not in the bbox
  CHECK(code_of("cube_unused_vertex.obj", true) == ErrorCode::mesh_unused_vertices);
}

TEST_CASE("self-intersection predicates on soups: shared vertex / shared edge / disjoint", "[mesh]") {
  const Point3 o = P("0", "0", "0"), a = P("2", "0", "0"), b = P("0", "2", "0");
  // shared vertex, the other triangle's opposite edge pierces the first: intersecting
  CHECK(self_intersecting_pairs(soup({o, a, b, P("0.5", "0.5", "-1"), P("0.5", "0.5", "1")}, {{0, 1, 2}, {0, 3, 4}})).size() == 1);
  // shared vertex only: not intersecting
  CHECK(self_intersecting_pairs(soup({o, a, b, P("0", "0", "1"), P("-1", "0", "1")}, {{0, 1, 2}, {0, 3, 4}})).empty());
  // shared vertex, coplanar overlapping wedges (small triangle inside the big one's corner)
  CHECK(self_intersecting_pairs(soup({o, a, b, P("0.5", "0.1", "0"), P("0.1", "0.5", "0")}, {{0, 1, 2}, {0, 3, 4}})).size() == 1);
  // shared edge o-a folded onto the same side in the same plane: intersecting
  CHECK(self_intersecting_pairs(soup({o, a, b, P("1", "1", "0")}, {{0, 1, 2}, {1, 0, 3}})).size() == 1);
  // shared edge, apex on the other side: a flat fold-free pair
  CHECK(self_intersecting_pairs(soup({o, a, b, P("1", "-1", "0")}, {{0, 1, 2}, {1, 0, 3}})).empty());
  // shared edge, dihedral not flat: never intersecting
  CHECK(self_intersecting_pairs(soup({o, a, b, P("1", "1", "1")}, {{0, 1, 2}, {1, 0, 3}})).empty());
  // disjoint indices but touching at a point: intersecting (touching counts)
  CHECK(self_intersecting_pairs(soup({o, a, b, P("1", "0", "0"), P("1", "0", "1"), P("1", "1", "1")},
                                     {{0, 1, 2}, {3, 4, 5}})).size() == 1);
  // disjoint, 1/1000 apart: not intersecting
  CHECK(self_intersecting_pairs(soup({o, a, b, P("0.5", "0.5", "0.001"), P("1", "0.5", "1"), P("0.5", "1", "1")},
                                     {{0, 1, 2}, {3, 4, 5}})).empty());
  // duplicate face
  CHECK(self_intersecting_pairs(soup({o, a, b}, {{0, 1, 2}, {0, 2, 1}})).size() == 1);
}

TEST_CASE("closed mesh whose adjacent triangles intersect through a shared vertex", "[mesh]") {
  // a unit cube whose vertex (1,1,1) is pushed through to (-1/2,-1/2,-1/2)... instead: an
  // octahedron-like closed surface with apex pulled through the opposite face is hard to build by
  // hand; we take the cube and move vertex 7 (1,1,1) to (1/4,1/4,-1): its faces pierce the bottom.
  Mesh m = fx("cube.obj");
  m.vertices[7] = P("0.25", "0.25", "-1");
  const MeshReport r = check_mesh(m);
  REQUIRE(r.error);
  CHECK(r.error->code() == ErrorCode::mesh_self_intersection);
  CHECK(r.self_intersections > r.self_intersections_nonadjacent);  // some pairs share a vertex
}

TEST_CASE("a cube rotated by an exact rational quaternion keeps its exact volume", "[mesh]") {
  const Mesh m = fx("cube.obj");
  const Matrix3 r = quaternion_to_matrix(1, 2, 3, 4);  // R = M(q)/30
  CHECK(q(determinant(r)) == "1");
  CHECK(q(r[0][0]) == "-2/3");
  const Mesh t = transformed(m, r, P("0.5", "-3", "1/7"));
  CHECK(q(mesh_volume(t)) == "1");
  const MeshReport rep = check_mesh(t);
  CHECK(rep.valid);
  const Point3 c = center_of_mass(t);
  CHECK(c == apply(r, P("0.5", "-3", "1/7"), P("0.5", "0.5", "0.5")));
  // a reflection flips the faces so the mesh stays outward
  Matrix3 refl{};
  refl[0] = {Rational(-1), Rational(0), Rational(0)};
  refl[1] = {Rational(0), Rational(1), Rational(0)};
  refl[2] = {Rational(0), Rational(0), Rational(1)};
  CHECK(check_mesh(transformed(m, refl, P("0", "0", "0"))).valid);
}

TEST_CASE("property: rotated and translated cubes keep volume 1 and move their centre exactly", "[property][mesh]") {
  const Mesh cube = read_mesh(fixture("geom3d/cube.obj"));
  rc::prop("volume and COM under exact rigid motions", [&cube] {
    const int w = *rc::gen::inRange(-20, 21), x = *rc::gen::inRange(-20, 21), y = *rc::gen::inRange(-20, 21),
              z = *rc::gen::inRange(-20, 21);
    RC_PRE(w != 0 || x != 0 || y != 0 || z != 0);
    const Matrix3 r = quaternion_to_matrix(w, x, y, z);
    const Point3 t{Rational(*rc::gen::inRange(-100, 100)) / 7, Rational(*rc::gen::inRange(-100, 100)) / 3, Rational(1) / 10};
    const Mesh m = transformed(cube, r, t);
    RC_ASSERT(mesh_volume(m) == 1);
    RC_ASSERT(center_of_mass(m) == apply(r, t, Point3{Rational(1) / 2, Rational(1) / 2, Rational(1) / 2}));
    MeshCheckOptions o;
    o.self_intersections = false;  // the exact pass is covered elsewhere; keep the property fast
    RC_ASSERT(check_mesh(m, o).valid);
  });
}

// ---- binary STL / PLY (issue #14) ------------------------------------------------------------
namespace {
// 0.1 rounded to binary32 / binary64, exact values (hand: 0.1·2^27 = 13421772.8 → 13421773;
// 0.1·2^55 = 3602879701896396.8 → 3602879701896397)
const char* kTenthF = "13421773/134217728";
const char* kTenthD = "3602879701896397/36028797018963968";
void check_tetra(const Mesh& m, const char* x) {
  REQUIRE(m.vertices.size() == 4);
  REQUIRE(m.faces.size() == 4);
  Rational xmax = 0;  // STL numbers its vertices in order of first use
  for (const Point3& v : m.vertices) xmax = std::max(xmax, v.x);
  CHECK(q(xmax) == x);
  CHECK(mesh_volume(m) == Q(x) / 6);  // tetrahedron (0,0,0),(x,0,0),(0,1,0),(0,0,1)
  CHECK(check_mesh(m).valid);
}
ErrorCode read_error(const std::string& name) {
  try {
    fx(name);
  } catch (const Error& e) {
    return e.code();
  }
  FAIL("no error reading " << name);
  return ErrorCode::internal;
}
}  // namespace

TEST_CASE("binary STL whose header starts with 'solid' is read as binary, floats exactly", "[mesh][binary]") {
  check_tetra(fx("tetra_bin_solid.stl"), kTenthF);
}

TEST_CASE("binary PLY: little-endian float, big-endian double, uint list counts, extra properties", "[mesh][binary]") {
  check_tetra(fx("tetra_le_float.ply"), kTenthF);
  check_tetra(fx("tetra_be_double.ply"), kTenthD);
  // --numbers binary32 applies to binary values too: the double 0.1 becomes the float 0.1
  check_tetra(read_mesh(fixture("geom3d/tetra_be_double.ply"), NumberModel::binary32), kTenthF);
}

TEST_CASE("malformed binary meshes give a typed error, never a crash or a huge allocation", "[mesh][binary]") {
  CHECK(read_error("tetra_bin_truncated.stl") == ErrorCode::mesh_syntax);
  CHECK(read_error("tetra_le_truncated.ply") == ErrorCode::mesh_syntax);
  CHECK(read_error("tetra_le_huge_count.ply") == ErrorCode::mesh_syntax);
  CHECK(read_error("tetra_le_huge_list.ply") == ErrorCode::mesh_syntax);
  // every proper prefix of a binary file is rejected with a typed error
  for (const char* name : {"tetra_le_float.ply", "tetra_be_double.ply", "tetra_bin_solid.stl"}) {
    const std::string path = fixture(std::string("geom3d/") + name);
    const std::string text = read_text_file(path);
    const std::string format = mesh_format_of(path);
    for (std::size_t n = 0; n < text.size(); ++n) {
      try {
        read_mesh_text(text.substr(0, n), format, name);
        FAIL(name << " prefix of " << n << " bytes was accepted");
      } catch (const Error& e) {
        CHECK(exit_code_for(e.code()) == ExitCode::invalid_input);
      }
    }
  }
}
