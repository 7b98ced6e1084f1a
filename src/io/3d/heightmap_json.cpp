// HeightmapReport -> JSON and SVG (issue #9; docs/geom3d.md). Formatting only.
#include "packoracle/heightmap_json.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "packoracle/scene3d_json.hpp"

namespace packoracle {

OrderedJson to_json(const HeightmapReport& r, bool all_cells) {
  OrderedJson o = OrderedJson::object();
  o["pitch"] = to_json(r.pitch);
  OrderedJson g = OrderedJson::object();
  g["i"] = OrderedJson::array({r.i_min, r.i_max});
  g["j"] = OrderedJson::array({r.j_min, r.j_max});
  o["grid"] = g;
  o["cells_with_solid"] = r.cells_with_solid;
  o["non_conservative"] = r.non_conservative;
  o["cells_without_sample"] = r.cells_without_sample;
  o["conservative"] = r.conservative;
  put_exact(o, "worst_deficit", r.worst_deficit);
  o["worst_cell"] = r.worst_cell ? OrderedJson::array({r.cells[*r.worst_cell].i, r.cells[*r.worst_cell].j})
                                 : OrderedJson(nullptr);
  OrderedJson cells = OrderedJson::array();
  for (const HeightCell& c : r.cells) {
    if (!all_cells && c.conservative()) continue;
    OrderedJson e = OrderedJson::object();
    e["i"] = c.i;
    e["j"] = c.j;
    e["bottom"] = to_json(c.bottom);
    e["top"] = to_json(c.top);
    e["sampled_bottom"] = c.sampled_bottom ? to_json(*c.sampled_bottom) : OrderedJson(nullptr);
    e["sampled_top"] = c.sampled_top ? to_json(*c.sampled_top) : OrderedJson(nullptr);
    e["kind"] = to_string(c.kind());
    put_exact(e, "deficit", c.deficit);
    cells.push_back(e);
  }
  o[all_cells ? "cells" : "non_conservative_cells"] = cells;
  return o;
}

OrderedJson heightmap_check_document(const HeightmapReport& r, const std::string& file, NumberModel numbers,
                                     const std::optional<Pose>& pose, bool all_cells) {
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = r.conservative ? "conservative" : "not_conservative";
  doc["file"] = file;
  doc["numbers"] = to_string(numbers);
  doc["pose"] = pose ? pose_json(*pose) : OrderedJson(nullptr);
  const OrderedJson body = to_json(r, all_cells);
  for (auto it = body.begin(); it != body.end(); ++it) doc[it.key()] = it.value();
  return doc;
}

std::string heightmap_svg(const HeightmapReport& r) {
  const long nx = r.i_max - r.i_min + 1, ny = r.j_max - r.j_min + 1;
  const long px = std::max(2L, std::min(24L, 1200 / std::max(nx, ny)));
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << nx * px << "\" height=\"" << ny * px
    << "\" viewBox=\"0 0 " << nx * px << ' ' << ny * px << "\">\n";
  o << "<title>packoracle heightmap-check: pitch " << to_string(r.pitch) << ", " << r.non_conservative
    << " non-conservative cells, worst deficit " << to_string(r.worst_deficit) << "</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  const double worst = to_double(r.worst_deficit);
  for (const HeightCell& c : r.cells) {
    std::string fill;
    if (c.conservative()) fill = "#9be39b";
    else if (!c.sampled_bottom) fill = "#5577dd";
    else {
      const double t = worst > 0 ? std::min(1.0, to_double(c.deficit) / worst) : 1.0;
      const int g = static_cast<int>(200 * (1 - t));
      char buf[16];
      std::snprintf(buf, sizeof buf, "#ff%02x%02x", g, g);
      fill = buf;
    }
    // y grows upwards in the grid, downwards in SVG
    o << "<rect x=\"" << (c.i - r.i_min) * px << "\" y=\"" << (r.j_max - c.j) * px << "\" width=\"" << px
      << "\" height=\"" << px << "\" fill=\"" << fill << "\"><title>(" << c.i << ',' << c.j
      << ") deficit " << to_string(c.deficit) << "</title></rect>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace packoracle
