// Input size limits for meshes (issue #13): faces and vertices per mesh, in every reader.
#include <catch2/catch.hpp>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"
#include "packoracle/mesh.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
namespace L = packoracle::limits;

namespace {
struct Lowered {
  explicit Lowered(const L::InputLimits& l) { L::set_input_limits(l); }
  ~Lowered() { L::set_input_limits(L::InputLimits{}); }
};
ErrorCode read_code(const std::string& name) {
  try {
    read_mesh(test::fixture("geom3d/" + name));
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::internal;  // read fine
}
}  // namespace

TEST_CASE("mesh input limits: faces and vertices per mesh, every format", "[geom3d][limits]") {
  // the tetrahedron has 4 faces and 4 vertices in every format
  for (const char* name : {"tetra.off", "tetra.ply", "tetra.stl", "tetra4.obj", "tetra_le_float.ply", "tetra_be_double.ply"}) {
    INFO(name);
    CHECK(read_code(name) == ErrorCode::internal);  // reads under the default limits
    L::InputLimits l;
    l.mesh_faces = 3;
    {
      Lowered g(l);
      CHECK(read_code(name) == ErrorCode::input_too_large);
    }
    l.mesh_faces = 4;
    l.mesh_vertices = 3;
    {
      Lowered g(l);
      CHECK(read_code(name) == ErrorCode::input_too_large);
    }
    l.mesh_vertices = 4;
    Lowered g(l);
    CHECK(read_code(name) == ErrorCode::internal);  // exactly at the limits
  }
}
