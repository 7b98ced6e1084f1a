// SVG writer (include/packoracle/svg.hpp, issue #2 item 4): structure, y-up transform, evenodd holes,
// exact-origin shift, escaping, determinism, degenerate extents, io errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "packoracle/error.hpp"
#include "packoracle/svg.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;
using packoracle::svg::LegendKind;
using packoracle::svg::Style;
using packoracle::svg::SvgDocument;

namespace {
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + 1)) ++n;
  return n;
}
Polygon square_with_hole() {
  return make_polygon({P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {{P(1, 1), P(1, 3), P(3, 3), P(3, 1)}});
}
}  // namespace

TEST_CASE("svg: polygon with hole is one evenodd path with two closed subpaths", "[svg]") {
  SvgDocument doc("t");
  doc.add_polygon(square_with_hole(), Style::face("#ff0000"));
  const std::string s = doc.str();
  CHECK(s.rfind("<?xml", 0) == 0);
  CHECK(count(s, "<svg ") == 1);
  CHECK(count(s, "</svg>") == 1);
  CHECK(count(s, "fill-rule=\"evenodd\"") == 1);
  // outer (CCW) and hole (CW), relative to the exact lower-left corner (0, 0)
  CHECK(s.find("d=\"M0 0 L4 0 L4 4 L0 4 Z M1 1 L1 3 L3 3 L3 1 Z\"") != std::string::npos);
}

TEST_CASE("svg: y axis points up through a negative y scale", "[svg]") {
  SvgDocument doc;
  doc.set_canvas(400, 400);
  doc.add_polygon(rect(0, 0, 2, 1), Style::face("#00ff00"));
  const std::string s = doc.str();
  // 2 × 1 box scaled to 400 px wide: s = 200; matrix(s 0 0 -s ox oy+h) with h = 200
  CHECK(s.find("transform=\"matrix(200 0 0 -200 50 ") != std::string::npos);
  // stroke widths are given in screen pixels: 1.5 px / 200 = 0.0075 user units
  CHECK(s.find("stroke-width=\"0.0075\"") != std::string::npos);
}

TEST_CASE("svg: coordinates are shifted by the exact lower-left corner before rounding", "[svg]") {
  // a 1e-9 feature at 1e9: absolute doubles would blur it; shifted values are exact small numbers
  const Rational big = Q("1000000000"), tiny = Q("1e-9");
  Polygon p = make_polygon({{big, big}, {big + tiny, big}, {big + tiny, big + tiny}, {big, big + tiny}}, {});
  SvgDocument doc;
  doc.add_polygon(p, Style::face("#0000ff"));
  const std::string s = doc.str();
  CHECK(s.find("d=\"M0 0 L1e-09 0 L1e-09 1e-09 L0 1e-09 Z\"") != std::string::npos);
  CHECK(s.find("nan") == std::string::npos);
  CHECK(s.find("inf") == std::string::npos);
  // the footer gives the exact extent
  CHECK(s.find("x: 1000000000 … 1000000001/1000000000") == std::string::npos);  // not this
  CHECK(s.find("x: 1000000000 … 1000000000000000001/1000000000") != std::string::npos);
}

TEST_CASE("svg: segments, points, labels, legend, notes", "[svg]") {
  SvgDocument doc("A & B <test>");
  doc.add_note("note \"1\"");
  doc.add_segment(P(0, 0), P("1/3", "1"), Style::line("#00a000", 5), "crack");
  doc.add_point(P("1/10", "1/5"), Style::marker("#d00000"), "bottom-left");
  doc.add_legend(LegendKind::line, Style::line("#00a000", 5), "crack");
  doc.add_legend(LegendKind::marker, Style::marker("#d00000"), "bottom-left");
  doc.add_legend(LegendKind::face, Style::face("#ff7f0e"), "face");
  const std::string s = doc.str();
  CHECK(s.find("<title>A &amp; B &lt;test&gt;</title>") != std::string::npos);
  CHECK(s.find("note &quot;1&quot;") != std::string::npos);
  // segment: halo line + coloured line; exact endpoints in its tooltip
  CHECK(count(s, "<line x1=\"0\" y1=\"0\"") == 2);
  CHECK(s.find("<title>crack (0, 0)–(1/3, 1)</title>") != std::string::npos);
  // point: halo circle + marker; exact coordinates in its tooltip
  CHECK(s.find("<title>bottom-left (1/10, 1/5)</title>") != std::string::npos);
  CHECK(count(s, "<circle cx=\"0.1\" cy=\"0.2\"") == 2);
  // labels are drawn twice (halo, then text) in screen space
  CHECK(count(s, ">bottom-left</text>") == 2 + 1);  // label ×2 + legend entry
  CHECK(count(s, ">crack</text>") == 2 + 1);  // label ×2 + legend entry
  CHECK(s.find("id=\"legend\"") != std::string::npos);
  CHECK(count(s, "<rect x=") >= 3);  // background, frame, legend box, face swatch
}

TEST_CASE("svg: layers group their elements in insertion order", "[svg]") {
  SvgDocument doc;
  doc.begin_layer("sheet");
  doc.add_polygon(rect(0, 0, 10, 10), Style::face("#cccccc"));
  doc.begin_layer("result");
  doc.add_region(Region{{rect(1, 1, 2, 2)}, {{P(3, 3), P(5, 3)}}, {P(7, 7)}}, Style::face("#ff7f0e"),
                 Style::line("#2ca02c"), Style::marker("#2ca02c"));
  const std::string s = doc.str();
  const size_t a = s.find("id=\"layer-sheet\""), b = s.find("id=\"layer-result\"");
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  CHECK(a < b);
  CHECK(count(s, "fill-rule=\"evenodd\"") == 2);
  CHECK(count(s, "<line x1=") == 2);
  CHECK(count(s, "<circle cx=") == 2);
}

TEST_CASE("svg: degenerate extents (one point, one segment, nothing) stay finite", "[svg]") {
  {
    SvgDocument doc;
    doc.add_point(P(5, 5), Style::marker("#000000"));
    const std::string s = doc.str();
    CHECK(s.find("nan") == std::string::npos);
    CHECK(s.find("inf") == std::string::npos);
    CHECK(s.find("<circle cx=\"0.5\" cy=\"0.5\"") != std::string::npos);  // centred in a unit box
  }
  {
    SvgDocument doc;
    doc.add_segment(P(0, 0), P(0, 4), Style::line("#000000"));
    const std::string s = doc.str();
    CHECK(s.find("nan") == std::string::npos);
    CHECK(s.find("<line x1=\"2\" y1=\"0\" x2=\"2\" y2=\"4\"") != std::string::npos);
  }
  {
    SvgDocument doc("empty");
    CHECK(doc.empty());
    const std::string s = doc.str();
    CHECK(s.find("(nothing drawn)") != std::string::npos);
    CHECK(count(s, "</svg>") == 1);
  }
}

TEST_CASE("svg: output is deterministic and write() round-trips; bad path is io_error", "[svg]") {
  auto make = [] {
    SvgDocument doc("det");
    doc.add_polygon(square_with_hole(), Style::face("#123456"), "A");
    doc.add_point(P("1/3", "2/3"), Style::marker("#654321"), "p");
    return doc;
  };
  const std::string s1 = make().str(), s2 = make().str();
  CHECK(s1 == s2);
  const std::string path = "/tmp/packoracle_test_svg_roundtrip.svg";
  make().write(path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == s1);
  std::remove(path.c_str());
  try {
    make().write("/nonexistent-dir/x.svg");
    FAIL("expected io_error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::io_error);
  }
}
