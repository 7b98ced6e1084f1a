// The ESICUP XML quarter-turn direction (issue #8; docs/diff.md §4), checked against the dataset's
// own NFPs: with the direction esicup::posed_polygon uses ((x, y) → (−y, x) per 90°, in the file's
// coordinates) the printed NFP of fu's polygon1 against polygon9 turned 90° / 270° differs from the
// exact one by far less area than with the opposite direction. Oracle: the areas of an independent
// float computation (pyclipper MinkowskiSum + XOR at scale 100, /usr/bin/python3; docs/diff.md §4):
// |XOR| = 31 (90°) and 23.5 (270°) with this direction, 186 and 206.5 with the opposite one.
#include <catch2/catch.hpp>

#include <filesystem>

#include "packoracle/diff2d.hpp"
#include "packoracle/esicup_xml.hpp"
#include "packoracle/nest2d.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;

namespace {

Rational mismatch(const esicup::XmlDocument& doc, const std::string& result_id, const Rational& angle) {
  const Polygon a = esicup::posed_polygon(doc.polygons.at("polygon1"), 0, true, "static");
  const Polygon b = esicup::posed_polygon(doc.polygons.at("polygon9"), angle, true, "orbiting");
  diff2d::Candidate c;
  c.faces.push_back(make_polygon(doc.polygons.at(result_id), {}));
  const diff2d::DiffResult d = diff2d::diff_nfp(a, b, c, diff2d::Interpretation::open);
  return d.false_free.area + d.false_blocked.area;
}

}  // namespace

TEST_CASE("esicup xml: the quarter-turn direction the files' NFPs fit (fu)", "[diff][esicup]") {
  const std::string path = data_root() + "/esicup/instances/esicup_original/fu/fu.xml";
  if (!std::filesystem::exists(path)) PACKORACLE_SKIP("no ESICUP data at " + path);
  const esicup::XmlDocument doc = esicup::read_xml(path);
  // the entries: static polygon1 at 0°, orbiting polygon9 at 90° (nfpPolygon33) and 270° (nfpPolygon35)
  bool seen33 = false, seen35 = false;
  for (const esicup::PairEntry& e : doc.nfps) {
    if (e.static_id != "polygon1" || e.orbiting_id != "polygon9" || e.static_angle != 0) continue;
    seen33 = seen33 || (e.orbiting_angle == 90 && e.result_id == "nfpPolygon33");
    seen35 = seen35 || (e.orbiting_angle == 270 && e.result_id == "nfpPolygon35");
  }
  REQUIRE(seen33);
  REQUIRE(seen35);
  // exact areas; the float oracle printed the same values (31.000, 23.500, 186.000, 206.500)
  const Rational m90 = mismatch(doc, "nfpPolygon33", 90), m90_opposite = mismatch(doc, "nfpPolygon33", -90);
  const Rational m270 = mismatch(doc, "nfpPolygon35", 270), m270_opposite = mismatch(doc, "nfpPolygon35", -270);
  CHECK(m90 == 31);
  CHECK(m270 == ratio(47, 2));
  CHECK(m90_opposite == 186);
  CHECK(m270_opposite == ratio(413, 2));
  CHECK(m90 * 4 < m90_opposite);
  CHECK(m270 * 4 < m270_opposite);
}
