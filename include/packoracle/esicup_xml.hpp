// packoracle/esicup_xml.hpp — reader of the ESICUP nesting XML (nesting.xsd): polygons and the
// dataset's own precomputed NFPs and IFPs (issue #8, `diff esicup-xml`, docs/diff.md §4).
// Number model: every coordinate read exactly from its text ("  2.00" is 2); rings are the x0/y0
// of each <segment> in order, not validated here (make_polygon is the caller's).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "packoracle/shape.hpp"

namespace packoracle::esicup {

struct PairEntry {                 // one <nfp> or <ifp>
  std::string static_id, orbiting_id, result_id;
  Rational static_angle, orbiting_angle;  // degrees, as written
  std::string static_mirror, orbiting_mirror;
};

struct XmlDocument {
  std::string name;
  std::map<std::string, Ring> polygons;  // by id
  std::vector<PairEntry> nfps, ifps;     // in file order
};

// Throws Error(io_error | invalid_argument | bad_number) naming the file and the element.
XmlDocument read_xml(const std::string& path);

// A polygon of an <nfp>/<ifp> entry in its pose: `angle` (a multiple of 90°) as k = angle/90 exact
// quarter turns (x, y) → (−y, x) in the file's own coordinates, then (bbox_min) translated so that
// its bounding box starts at (0, 0). The direction is the one the files' NFPs fit (docs/diff.md §4:
// 425 of 578 rotated fu/mao/marques NFPs are closer under it, 5 under the opposite one).
// Throws Error(invalid_argument) naming `where` for another angle or an invalid ring.
Polygon posed_polygon(const Ring& ring, const Rational& angle, bool bbox_min, const std::string& where);

}  // namespace packoracle::esicup
