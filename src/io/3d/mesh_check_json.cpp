// MeshReport -> JSON (issue #9; docs/geom3d.md). Formatting only: every figure is a report field.
#include "packoracle/mesh_check_json.hpp"

namespace packoracle {

namespace {
OrderedJson pairs_json(const std::vector<std::pair<long, long>>& v) {
  OrderedJson a = OrderedJson::array();
  for (const auto& [x, y] : v) a.push_back(OrderedJson::array({x, y}));
  return a;
}
OrderedJson opt_count(bool present, long n) { return present ? OrderedJson(n) : OrderedJson(nullptr); }
}  // namespace

OrderedJson to_json(const MeshReport& r) {
  OrderedJson o = OrderedJson::object();
  o["valid"] = r.valid;
  o["closed"] = r.closed;
  o["manifold"] = r.manifold;
  o["oriented"] = r.oriented;
  o["outward"] = r.outward;
  o["self_intersections"] = opt_count(r.self_intersections_checked, r.self_intersections);
  o["self_intersections_nonadjacent"] = opt_count(r.self_intersections_checked, r.self_intersections_nonadjacent);
  o["components"] = r.components;
  o["cavities"] = r.cavities;
  o["genus"] = r.genus ? OrderedJson(*r.genus) : OrderedJson(nullptr);
  o["euler_characteristic"] = r.euler_characteristic;
  o["degenerate_faces"] = r.degenerate_faces;
  o["unused_vertices"] = r.unused_vertices;
  o["vertices"] = r.vertices;
  o["faces"] = r.faces;
  o["edges"] = r.edges;
  o["boundary_edges"] = r.boundary_edges;
  o["nonmanifold_edges"] = r.nonmanifold_edges;
  o["nonmanifold_vertices"] = r.nonmanifold_vertices;
  o["orientation_conflicts"] = r.orientation_conflicts;
  put_exact(o, "volume", r.volume);
  OrderedJson cvol = OrderedJson::array();
  for (const auto& v : r.component_volumes) cvol.push_back(to_json(v));
  o["component_volumes"] = cvol;
  const bool com = sgn(r.volume) != 0;  // the centre of mass is defined only for volume ≠ 0
  o["center_of_mass"] = com ? to_json(r.center_of_mass) : OrderedJson(nullptr);
  o["center_of_mass_double"] = com ? to_json_double(r.center_of_mass) : OrderedJson(nullptr);
  o["bbox"] = to_json(r.bbox);
  OrderedJson bd = OrderedJson::object();
  bd["min"] = to_json_double(r.bbox.min);
  bd["max"] = to_json_double(r.bbox.max);
  o["bbox_double"] = bd;
  OrderedJson first = OrderedJson::object();
  first["boundary_edges"] = pairs_json(r.first_boundary_edges);
  first["nonmanifold_edges"] = pairs_json(r.first_nonmanifold_edges);
  first["nonmanifold_vertices"] = r.first_nonmanifold_vertices;
  first["orientation_conflicts"] = pairs_json(r.first_conflict_edges);
  first["degenerate_faces"] = r.first_degenerate_faces;
  first["unused_vertices"] = r.first_unused_vertices;
  first["self_intersecting_pairs"] = pairs_json(r.first_self_intersecting_pairs);
  o["first"] = first;
  if (r.error) {
    OrderedJson e = OrderedJson::object();
    e["code"] = to_string(r.error->code());
    e["message"] = r.error->message();
    e["item"] = r.error->item() ? OrderedJson(*r.error->item()) : OrderedJson(nullptr);
    e["vertex"] = r.error->vertex() ? OrderedJson(*r.error->vertex()) : OrderedJson(nullptr);
    o["error"] = e;
  }
  return o;
}

OrderedJson mesh_check_document(const MeshReport& r, const std::string& file, NumberModel numbers, bool require_simple) {
  OrderedJson full = OrderedJson::object();
  full["file"] = file;
  full["numbers"] = to_string(numbers);
  full["require_simple"] = require_simple;
  const OrderedJson body = to_json(r);
  for (auto it = body.begin(); it != body.end(); ++it) full[it.key()] = it.value();
  return full;
}

}  // namespace packoracle
