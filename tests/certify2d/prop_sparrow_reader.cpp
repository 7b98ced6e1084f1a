// The direct sparrow reader (src/io/sparrow_reader.cpp, issue #12 goal B) against the nlohmann DOM
// reader (read_layouts on parse_json_exact's document, the reader it replaces on its subset):
// on generated solution + instance documents, whenever the direct reader answers, the DOM reader
// gives the same Layout (every field, exact rationals); when the DOM reader refuses, the direct
// reader refuses too; and read_layouts (direct first, DOM after) gives the DOM's Layout or the same
// error code and message. Documents: hard literals (long decimals, exponents, -0, 1e308, 1e309,
// 1e400, integers beyond 2^64, binary64-printed values) under the three number models, numbers
// written as strings / booleans / arrays, extra and nested keys, then corruptions: truncation,
// a replaced byte, duplicate keys, non-UTF-8 and escaped strings, deep nesting, a BOM, trailing text.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/layout_formats.hpp"
#include "src/io/sparrow_reader.hpp"
#include "tests/layout_dump.hpp"

using namespace packoracle;
using namespace packoracle::certify;
namespace fs = std::filesystem;

namespace {

std::string dump(const Layout& L) { return packoracle::test::layout_dump(L); }

// Half of the documents are "clean": no wrong-typed or out-of-limit numbers (the direct reader's
// subset, unless corrupted afterwards); the others mix those in.
bool g_clean = true;

std::string hard_literal() {
  if (!g_clean && *rc::gen::inRange(0, 6) == 0)
    return *rc::gen::element<std::string>("1e308", "1e309", "1e400", "1e15", "1000000000000001", "123456789012345678901234567890",
                                          "18446744073709551616", "-9223372036854775809", "1e-400", "-1e16");
  switch (*rc::gen::inRange(0, 6)) {
    case 0: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", *rc::gen::inRange(-20000000, 20000000) / 1024.0 + 1e-7 * *rc::gen::inRange(0, 1000));
      return buf;
    }
    case 1: return std::to_string(*rc::gen::inRange(-3000, 3000));
    case 2: return std::to_string(*rc::gen::inRange(0, 3000)) + "." + std::to_string(*rc::gen::inRange(0, 100000));
    default:
      return *rc::gen::element<std::string>("0", "-0", "-0.0", "0.1", "1914.5146", "3.14159265358979323846264338327950288419716939937510",
                                            "1e3", "2.5E-3", "1e+2", "-1.5e-7", "0.30000000000000004", "16777217", "9007199254740993",
                                            "1E0", "0e0", "-0e-0", "123456789012.000000000001", "-4503599627370497.5e-3");
  }
}
std::string positive_literal() {
  return *rc::gen::element<std::string>("5000", "9747.16", "0.1", "1e4", "4900.0", "16777217", "3.3333333333333333333333", "2.5E+3");
}
// a number field: usually a literal, sometimes the wrong JSON type
std::string num(const std::string& lit) {
  if (g_clean) return lit;
  switch (*rc::gen::inRange(0, 12)) {
    case 0: return "\"" + lit + "\"";  // the DOM reader reads number strings too
    case 1: return "true";
    case 2: return "null";
    case 3: return "[" + lit + "]";
    default: return lit;
  }
}
std::string integer(long v) {
  if (g_clean) return std::to_string(v);
  switch (*rc::gen::inRange(0, 12)) {
    case 0: return std::to_string(v) + ".0";
    case 1: return "\"" + std::to_string(v) + "\"";
    case 2: return "18446744073709551615";
    case 3: return "-1";
    default: return std::to_string(v);
  }
}

struct Docs {
  std::string solution, instance;
};

Docs gen_docs(const std::string& instance_rel) {
  const int n = *rc::gen::inRange(1, 4);
  std::string items;
  for (int k = 0; k < n; ++k) {
    const int id = *rc::gen::inRange(0, 4) == 0 ? (n - 1 - k) : k;  // sometimes reversed ids
    std::string it = "{\"id\": " + integer(id) + ", \"demand\": " + integer(*rc::gen::inRange(0, 3));
    if (*rc::gen::inRange(0, 3) == 0) it += ", \"dxf\": \"dxf/i_" + std::to_string(k) + ".dxf\"";
    switch (*rc::gen::inRange(0, 5)) {
      case 0: it += ", \"allowed_orientations\": [0.0, 180.0]"; break;
      case 1: it += ", \"allowed_orientations\": []"; break;
      case 2: it += ", \"allowed_orientations\": null"; break;
      case 3: it += ", \"allowed_orientations\": [" + num(hard_literal()) + ", -90]"; break;
      default: break;
    }
    if (*rc::gen::inRange(0, 6) == 0) it += ", \"min_quality\": " + std::string(*rc::gen::inRange(0, 2) ? "null" : "2");
    if (*rc::gen::inRange(0, 6) == 0) it += ", \"zones\": [{\"quality\": 1, \"shape\": {\"type\": \"rectangle\", \"data\": {\"x\": [1, 2]}}}]";
    const std::string type = !g_clean && *rc::gen::inRange(0, 10) == 0 ? "polygon" : "simple_polygon";
    it += ", \"shape\": {\"type\": \"" + type + "\", \"data\": [[" + num(hard_literal()) + ", " + num(hard_literal()) +
          "], [30000, 0.0], [0, 30000.5]" + (*rc::gen::inRange(0, 3) == 0 ? ", [-1, -2]" : "") + "]}}";
    items += (k ? ", " : "") + it;
  }
  Docs d;
  d.instance = "{\"name\": \"gen\", \"items\": [" + items + "], \"strip_height\": " + num(g_clean ? positive_literal() : hard_literal()) + "}";
  std::string placed;
  const int m = *rc::gen::inRange(0, 4);
  for (int k = 0; k < m; ++k) {
    const std::string rot = *rc::gen::element<std::string>("0", "90", "-180", "180.0", "270", "45", "-0", "1e1");
    placed += std::string(k ? ", " : "") + "{\"item_id\": " + integer(*rc::gen::inRange(0, n + 1) % (n + (*rc::gen::inRange(0, 20) == 0))) +
              ", \"transformation\": {\"rotation\": " + num(rot) + ", \"translation\": [" + num(hard_literal()) + ", " + num(hard_literal()) + "]}}";
  }
  const std::string density = *rc::gen::element<std::string>("0.89", "\"89.3 %\"", "null", "true", "7", "-0", "1e-3", "[1]");
  const bool root_density = *rc::gen::inRange(0, 2) == 0;
  d.solution = "{\"_provenance\": \"generated\", \"instance\": \"" + instance_rel + "\", \"strip_width\": " + num(g_clean ? positive_literal() : hard_literal()) +
               (root_density ? ", \"density\": " + density : "") + ", \"layout\": {\"container_id\": 0, \"placed_items\": [" + placed + "]" +
               (!root_density || *rc::gen::inRange(0, 2) ? ", \"density\": 0.5" : "") + "}}";
  return d;
}

// One corruption of the text (or none).
std::string corrupt(std::string s) {
  switch (*rc::gen::inRange(0, 16)) {
    case 0: return s.substr(0, *rc::gen::inRange<size_t>(0, s.size()));
    case 1: {
      const size_t i = *rc::gen::inRange<size_t>(0, s.size());
      s[i] = *rc::gen::element<char>('{', '}', '[', ']', ',', ':', '"', '0', '-', '.', 'e', ' ', '\xff', '\0', 'a', '\\');
      return s;
    }
    case 2: return "{\"k\": 1, \"k\": 2, " + s.substr(1);                    // duplicate key
    case 3: return "{\"_note\": \"caf\xc3\xa9 \xff\", " + s.substr(1);        // non-UTF-8 (and UTF-8) in a string
    case 4: return "{\"_note\": \"a\\nb \\u00e9\", " + s.substr(1);            // escapes
    case 5: {                                                                 // deep nesting in an ignored key
      const int depth = *rc::gen::element(50, 199, 201, 400);
      return "{\"_deep\": " + std::string(depth, '[') + std::string(depth, ']') + ", " + s.substr(1);
    }
    case 6: return "\xEF\xBB\xBF" + s;  // byte-order mark
    case 7: return s + *rc::gen::element<std::string>(" x", "{}", "\n", " \t\r\n");
    case 8: return "{\"_big\": " + hard_literal() + ", \"_obj\": {\"a\": [true, false, null, -0.5e-3, \"\"]}, " + s.substr(1);
    default: return s;
  }
}

struct Outcome {
  bool ok = false;
  std::string text;  // dump, or "code: message"
};
template <class F>
Outcome run(F f) {
  try {
    std::vector<Layout> v = f();
    return {true, v.size() == 1 ? dump(v[0]) : "layouts: " + std::to_string(v.size())};
  } catch (const Error& e) {
    return {false, std::string(to_string(e.code())) + ": " + e.message()};
  }
}

void write(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

}  // namespace

TEST_CASE("sparrow direct reader = nlohmann DOM reader on generated documents", "[property][certify]") {
  const fs::path dir = fs::temp_directory_path() / ("packoracle_prop_sparrow_" + std::to_string(getpid()));
  fs::create_directories(dir / "instances" / "spp");
  const std::string sol_path = (dir / "gen.solution.json").string();
  long direct = 0, dom_ok = 0, cases = 0;
  rc::prop("direct answer = DOM answer; read_layouts = DOM outcome", [&] {
    ++cases;
    g_clean = *rc::gen::arbitrary<bool>();
    Docs d = gen_docs("instances/spp/gen.json");
    const bool corrupt_solution = *rc::gen::arbitrary<bool>();
    const bool keep = g_clean && *rc::gen::inRange(0, 4) != 0;  // most clean documents stay valid
    const std::string sol = corrupt_solution && !keep ? corrupt(d.solution) : d.solution;
    const std::string inst = corrupt_solution || keep ? d.instance : corrupt(d.instance);
    write(dir / "gen.solution.json", sol);
    write(dir / "instances" / "spp" / "gen.json", inst);
    ReadRequest rq;
    rq.layout_path = sol_path;
    rq.numbers = *rc::gen::element(NumberModel::decimal, NumberModel::binary64, NumberModel::binary32);
    if (*rc::gen::inRange(0, 5) == 0) rq.instance_path = (dir / "instances" / "spp" / "gen.json").string();
    const Outcome dom = run([&] { return read_layouts(parse_json_exact(read_text_file(sol_path), sol_path), rq); });
    std::optional<Layout> fast;
    try {
      fast = detail::read_sparrow_direct(rq, sol);
    } catch (const std::exception& e) {
      RC_FAIL(std::string("the direct reader threw: ") + e.what());
    }
    if (fast) {
      ++direct;
      RC_ASSERT(dom.ok);
      RC_ASSERT(dump(*fast) == dom.text);
    }
    dom_ok += dom.ok;
    const Outcome both = run([&] { return read_layouts(rq); });
    RC_ASSERT(both.ok == dom.ok);
    RC_ASSERT(both.text == dom.text);
  });
  fs::remove_all(dir);
  INFO("direct " << direct << ", DOM ok " << dom_ok << ", cases " << cases);
  // the direct reader is not vacuous (~20 % of the cases answer; relative to the cases run, since
  // the sanitized runs use 15 cases)
  CHECK((direct > 0 && direct * 20 >= cases));
  CHECK(dom_ok > direct / 2);
  CHECK(dom_ok > 0);
}

TEST_CASE("sparrow direct reader: hand-checked documents", "[certify]") {
  const fs::path dir = fs::temp_directory_path() / ("packoracle_sparrow_direct_" + std::to_string(getpid()));
  fs::create_directories(dir / "instances");
  const std::string inst = R"({"name": "t", "strip_height": 10, "items": [
      {"id": 0, "demand": 1, "allowed_orientations": [0.0, -90], "shape": {"type": "simple_polygon", "data": [[0,0],[2,0],[2,1],[0,1]]}}]})";
  write(dir / "instances" / "t.json", inst);
  const std::string sol = R"({"instance": "instances/t.json", "strip_width": 0.1, "layout": {"placed_items": [
      {"item_id": 0, "transformation": {"rotation": -0, "translation": [1e-1, -0.0]}}], "density": 0.25}})";
  write(dir / "s.json", sol);
  ReadRequest rq;
  rq.layout_path = (dir / "s.json").string();
  const std::optional<Layout> L = detail::read_sparrow_direct(rq, sol);
  REQUIRE(L);
  CHECK(*L->strip_width == Rational(1, 10));  // 0.1 read from its text
  CHECK(*L->strip_height == 10);
  REQUIRE(L->items.size() == 1);
  CHECK(L->items[0].orientations->at(1) == 270);  // −90 mod 360
  CHECK(L->items[0].shape.outer.size() == 4);
  REQUIRE(L->placements.size() == 1);
  CHECK(L->placements[0].translation.x == Rational(1, 10));
  CHECK(L->placements[0].translation.y == 0);
  REQUIRE(L->claims.size() == 1);
  CHECK(L->claims[0].text == "0.25");
  CHECK(L->claims[0].source == "solution.layout.density");
  // binary32: 0.1 becomes the float nearest to 1/10
  rq.numbers = NumberModel::binary32;
  CHECK(*detail::read_sparrow_direct(rq, sol)->strip_width == Rational(static_cast<double>(0.1f)));
  // outside the subset: a duplicate key, an escaped string, a number as a string
  CHECK_FALSE(detail::read_sparrow_direct(rq, R"({"instance": "instances/t.json", "instance": "x", "strip_width": 1, "layout": {"placed_items": []}})"));
  CHECK_FALSE(detail::read_sparrow_direct(rq, R"({"instance": "instances\/t.json", "strip_width": 1, "layout": {"placed_items": []}})"));
  CHECK_FALSE(detail::read_sparrow_direct(rq, R"({"instance": "instances/t.json", "strip_width": "1", "layout": {"placed_items": []}})"));
  CHECK(detail::read_sparrow_direct(rq, R"({"instance": "instances/t.json", "strip_width": 1, "layout": {"placed_items": []}})"));
  fs::remove_all(dir);
}
