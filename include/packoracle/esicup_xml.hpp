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

}  // namespace packoracle::esicup
