// Corpus tests on ../shared/data (issue #4, part A): ETH exact volumes, EPFL validity, edge cases.
// Each test SKIPS (WARN) when the data folder is absent.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
namespace fs = std::filesystem;

namespace {
bool have(const std::string& dir) {
  if (fs::is_directory(dir)) return true;
  test::note_skip("data folder " + dir + " not found (set PACKORACLE_DATA)");
  return false;
}
// drops unused vertices (test helper; the library never repairs)
Mesh compact(const Mesh& m) {
  std::vector<long> id(m.vertices.size(), -1);
  Mesh out;
  for (const auto& f : m.faces)
    for (auto v : f)
      if (id[v] < 0) {
        id[v] = static_cast<long>(out.vertices.size());
        out.vertices.push_back(m.vertices[v]);
      }
  for (const auto& f : m.faces)
    out.faces.push_back({static_cast<std::uint32_t>(id[f[0]]), static_cast<std::uint32_t>(id[f[1]]),
                         static_cast<std::uint32_t>(id[f[2]])});
  return out;
}
}  // namespace

TEST_CASE("ETH stones: exact volumes equal mesh_stats.json, bbox too, all valid genus 0", "[corpus][mesh]") {
  const std::string dir = test::data_root() + "/eth1100_subset";
  if (!have(dir)) return;
  const Json stats = nlohmann::json::parse(read_text_file(dir + "/mesh_stats.json"));
  REQUIRE(stats.size() == 16);
  for (const auto& s : stats) {
    const std::string file = s["file"].get<std::string>();
    INFO(file);
    const Mesh m = read_mesh(dir + "/" + file);
    const MeshReport r = check_mesh(m);
    CHECK(r.valid);
    CHECK(r.genus == std::optional<long>(0));
    CHECK(r.components == 1);
    CHECK(r.vertices == s["vertices"].get<std::size_t>());
    CHECK(r.faces == s["faces"].get<std::size_t>());
    CHECK(r.edges == s["edges"].get<std::size_t>());
    // exact rational comparison (the file holds "p/q" strings)
    CHECK(r.volume == parse_exact(s["signed_volume_exact"].get<std::string>()));
    CHECK(mesh_volume(m) == r.volume);
    for (int k = 0; k < 3; ++k) {
      const Rational lo = parse_exact(s["bbox_min"][k].get<std::string>());
      const Rational hi = parse_exact(s["bbox_max"][k].get<std::string>());
      CHECK((k == 0 ? r.bbox.min.x : k == 1 ? r.bbox.min.y : r.bbox.min.z) == lo);
      CHECK((k == 0 ? r.bbox.max.x : k == 1 ? r.bbox.max.y : r.bbox.max.z) == hi);
    }
  }
}

TEST_CASE("EPFL stones: all 60 valid, genus 0, one component, no unused vertices", "[corpus][mesh]") {
  const std::string dir = test::data_root() + "/stones3d/epfl_stonepacking3d_ex19";
  if (!have(dir)) return;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".obj") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() == 60);
  MeshCheckOptions simple;
  simple.require_simple = true;
  for (const auto& f : files) {
    INFO(f);
    const MeshReport r = check_mesh(read_mesh(f), simple);
    CHECK(r.valid);
    CHECK(r.vertices == 502);
    CHECK(r.faces == 1000);
    CHECK(r.self_intersections == 0);
    CHECK(sgn(r.volume) > 0);
  }
}

TEST_CASE("stones3d edge cases: each gets its specific result", "[corpus][mesh]") {
  const std::string dir = test::data_root() + "/stones3d/edge_cases";
  if (!have(dir)) return;
  MeshCheckOptions simple;
  simple.require_simple = true;
  {
    const Mesh m = read_mesh(dir + "/epfl_ex19_stone_054_genus2.obj");
    const MeshReport r = check_mesh(m);
    CHECK(r.valid);  // a genus-2 closed oriented surface bounds a valid solid
    CHECK(r.genus == std::optional<long>(2));
    CHECK(r.euler_characteristic == -2);
    CHECK(r.unused_vertices == 6);
    const MeshReport s = check_mesh(m, simple);
    REQUIRE(s.error);
    CHECK(s.error->code() == ErrorCode::mesh_genus);  // its specific defect comes before the stray vertices
    const MeshReport g = check_mesh(compact(m), simple);
    REQUIRE(g.error);
    CHECK(g.error->code() == ErrorCode::mesh_genus);
  }
  {
    const Mesh m = read_mesh(dir + "/epfl_ex19_stone_106_two_shells.obj");
    const MeshReport r = check_mesh(m);
    CHECK(r.valid);  // the second shell is an inward cavity nested in the first
    CHECK(r.components == 2);
    CHECK(r.cavities == 1);
    CHECK(r.euler_characteristic == 4);
    CHECK(r.genus == std::optional<long>(0));
    CHECK(r.unused_vertices == 4);
    CHECK(sgn(r.component_volumes.at(1)) < 0);
    // the component count is its specific defect (checked before the stray vertices)
    MeshReport s = check_mesh(m, simple);
    REQUIRE(s.error);
    CHECK(s.error->code() == ErrorCode::mesh_multiple_components);
    s = check_mesh(compact(m), simple);
    REQUIRE(s.error);
    CHECK(s.error->code() == ErrorCode::mesh_multiple_components);
  }
  {
    const MeshReport r = check_mesh(read_mesh(dir + "/epfl_ex19_stone_066_unused_vertices.obj"));
    CHECK(r.valid);
    CHECK(r.unused_vertices == 18);
    CHECK(r.genus == std::optional<long>(0));
    const MeshReport s = check_mesh(read_mesh(dir + "/epfl_ex19_stone_066_unused_vertices.obj"), simple);
    REQUIRE(s.error);
    CHECK(s.error->code() == ErrorCode::mesh_unused_vertices);
  }
  {
    const MeshReport r = check_mesh(read_mesh(dir + "/epfl_ex18_stone_153_open_selfintersecting.obj"));
    REQUIRE(r.error);
    CHECK(r.error->code() == ErrorCode::mesh_open);
    CHECK(r.boundary_edges == 164);
    CHECK(r.components == 4);
    CHECK(r.self_intersections_nonadjacent == 725);  // = tools/check_selfx.py (non-adjacent pairs)
    CHECK(r.self_intersections == 725);              // no adjacent pair intersects in this scan
    CHECK_THAT(r.error->message(), Catch::Contains("boundary edge (22, 27)"));
  }
}
