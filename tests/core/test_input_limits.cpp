// Input size limits (issue #13, docs/robustness.md "Input size limits"): each reader refuses an input
// over a limit with input_too_large (exit 3), and accepts one at the limit. The limits are lowered
// here so the inputs stay small; tests/cli/resource_limits.case.sh tries the real default once.
#include <catch2/catch.hpp>

#include <cstdio>
#include <functional>
#include <fstream>
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"
#include "packoracle/json_io.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
namespace L = packoracle::limits;

namespace {
// Restores the default limits when a test ends.
struct Lowered {
  explicit Lowered(const L::InputLimits& l) { L::set_input_limits(l); }
  ~Lowered() { L::set_input_limits(L::InputLimits{}); }
};
ErrorCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::internal;  // nothing thrown
}
std::string ring_text(int n) {  // a convex n-gon with integer-ish coordinates, as JSON
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + std::string("[") + std::to_string(i) + "," + std::to_string(i * i) + "]";
  return s + "]";
}
}  // namespace

TEST_CASE("input limits: the defaults are far above the largest real inputs", "[core][limits]") {
  const L::InputLimits d;
  CHECK(d.file_bytes == (1ull << 30));         // largest real JSON: 1.4 MB (esicup bpp/baldacci3.json)
  CHECK(d.shape_vertices == 1000000u);         // largest real shape: 1884 vertices (baldacci3)
  CHECK(d.layout_items == 1000000u);           // largest real layout: 161 placements (sparrow gardeyn6)
  CHECK(d.mesh_faces == 10000000u);            // largest real mesh: 2544 faces (eth1100_subset/0476.obj)
  CHECK(L::input_limits().shape_vertices == d.shape_vertices);
}

TEST_CASE("input limits: vertices per shape, outer ring and holes together", "[core][limits]") {
  L::InputLimits l;
  l.shape_vertices = 10;
  Lowered g(l);
  auto shape = [](int outer, bool hole) {
    return parse_json_exact("{\"outer\": " + ring_text(outer) + (hole ? ", \"holes\": [[[1,2],[2,3],[1,3]]]" : "") + "}", "t");
  };
  CHECK(code_of([&] { read_shape(shape(11, false), NumberModel::decimal, std::nullopt, "s"); }) == ErrorCode::input_too_large);
  CHECK(code_of([&] { read_shape(shape(8, true), NumberModel::decimal, std::nullopt, "s"); }) == ErrorCode::input_too_large);  // 8 + 3
  // at the limit the limit says nothing (the shape may fail validation for its own reasons)
  CHECK(code_of([&] { read_shape(shape(10, false), NumberModel::decimal, std::nullopt, "s"); }) != ErrorCode::input_too_large);
  CHECK(code_of([&] { read_shape(shape(7, true), NumberModel::decimal, std::nullopt, "s"); }) != ErrorCode::input_too_large);
  try {
    read_shape(shape(11, false), NumberModel::decimal, 4, "s");
  } catch (const Error& e) {
    CHECK(e.message().find("11 vertices in one shape, more than the limit of 10") != std::string::npos);
    CHECK(exit_code_for(e.code()) == ExitCode::invalid_input);
  }
}

TEST_CASE("input limits: file size, before the file is read", "[core][limits]") {
  const std::string path = test::fixture("shapes/square_with_hole.json");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  REQUIRE(size > 10);
  L::InputLimits l;
  l.file_bytes = size - 1;
  {
    Lowered g(l);
    CHECK(code_of([&] { read_text_file(path); }) == ErrorCode::input_too_large);
  }
  l.file_bytes = size;
  Lowered g(l);
  CHECK(read_text_file(path).size() == size);
}
