// Python bindings of the 3D checks (issue #4 / #9): Mesh, MeshReport (mesh_check) and the
// certify3d report with its stone and pair records, same fields as the C++ values
// (mesh_check.hpp, certify3d.hpp). The kernels run with the GIL released.
#include "packoracle/certify3d.hpp"
#include "packoracle/certify3d_json.hpp"
#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/mesh_check_json.hpp"
#include "packoracle/scene3d.hpp"
#include "packoracle/scene3d_json.hpp"
#include "python/src/pybind_common.hpp"

namespace packoracle::py {
namespace {

using namespace pybind11::literals;

// The typed packoracle.errors instance of an Error (a value in a report, not raised).
pyb::object error_object(const std::optional<Error>& e) {
  if (!e) return pyb::none();
  return pyb::module_::import("packoracle.errors")
      .attr("_from_core")(to_string(e->code()), e->message(), e->item() ? pyb::object(pyb::int_(*e->item())) : pyb::none(),
                          e->vertex() ? pyb::object(pyb::int_(*e->vertex())) : pyb::none());
}

pyb::tuple box_of(const Box3& b) { return pyb::make_tuple(b.min, b.max); }

#define RO3(T, f) .def_readonly(#f, &T::f)

}  // namespace
}  // namespace packoracle::py

PACKORACLE_PY_BIND_ORDERED(0, geometry3d_types) {
  using namespace packoracle;
  using namespace packoracle::py;
  pyb::class_<Mesh>(m, "Mesh", "A triangle mesh with exact vertices (mesh.hpp); Mesh(vertices, faces).")
      .def(pyb::init([](std::vector<Point3> v, std::vector<std::array<std::uint32_t, 3>> f) { return Mesh{std::move(v), std::move(f)}; }),
           "vertices"_a, "faces"_a)
      RO3(Mesh, vertices) RO3(Mesh, faces)
      .def("__repr__", [](const Mesh& x) {
        return "Mesh(" + std::to_string(x.vertices.size()) + " vertices, " + std::to_string(x.faces.size()) + " faces)";
      });
  pyb::class_<MeshReport>(m, "MeshReport", "the result of mesh_check (mesh_check.hpp; keys in docs/geom3d.md)")
      RO3(MeshReport, vertices) RO3(MeshReport, faces) RO3(MeshReport, edges) RO3(MeshReport, used_vertices)
      RO3(MeshReport, closed) RO3(MeshReport, manifold) RO3(MeshReport, oriented) RO3(MeshReport, outward)
      RO3(MeshReport, boundary_edges) RO3(MeshReport, nonmanifold_edges) RO3(MeshReport, nonmanifold_vertices)
      RO3(MeshReport, orientation_conflicts) RO3(MeshReport, degenerate_faces) RO3(MeshReport, unused_vertices)
      RO3(MeshReport, self_intersections_checked) RO3(MeshReport, self_intersections)
      RO3(MeshReport, self_intersections_nonadjacent) RO3(MeshReport, components) RO3(MeshReport, cavities)
      RO3(MeshReport, euler_characteristic) RO3(MeshReport, genus) RO3(MeshReport, volume)
      RO3(MeshReport, component_volumes) RO3(MeshReport, center_of_mass)
      .def_property_readonly("bbox", [](const MeshReport& r) { return box_of(r.bbox); })
      RO3(MeshReport, first_boundary_edges) RO3(MeshReport, first_nonmanifold_edges) RO3(MeshReport, first_conflict_edges)
      RO3(MeshReport, first_nonmanifold_vertices) RO3(MeshReport, first_degenerate_faces)
      RO3(MeshReport, first_unused_vertices) RO3(MeshReport, first_self_intersecting_pairs) RO3(MeshReport, valid)
      .def_property_readonly("error", [](const MeshReport& r) { return error_object(r.error); },
                             "the first failed check as a packoracle.errors instance (not raised), or None")
      .def("to_json", [](const MeshReport& r) { return dump(to_json(r)); }, "the report's JSON object (docs/geom3d.md)")
      .def("__repr__", [](const MeshReport& r) {
        return std::string("MeshReport(valid=") + (r.valid ? "True" : "False") + ", volume=" + to_string(r.volume) + ")";
      });

  pyb::enum_<PairRelation>(m, "PairRelation")
      .value("separate", PairRelation::separate).value("touching", PairRelation::touching)
      .value("overlap", PairRelation::overlap).value("unchecked", PairRelation::unchecked);
  pyb::enum_<DropEvent>(m, "DropEvent")
      .value("floor", DropEvent::floor).value("vertex_face", DropEvent::vertex_face).value("face_vertex", DropEvent::face_vertex)
      .value("edge_edge", DropEvent::edge_edge).value("overlap", DropEvent::overlap).value("none", DropEvent::none);
  pyb::class_<StoneResult>(m, "StoneResult")
      RO3(StoneResult, id) RO3(StoneResult, id_is_number) RO3(StoneResult, mesh) RO3(StoneResult, mesh_valid)
      .def_property_readonly("mesh_error", [](const StoneResult& s) { return error_object(s.mesh_error); })
      RO3(StoneResult, rigid) RO3(StoneResult, orthonormality_deviation) RO3(StoneResult, det_minus_one)
      RO3(StoneResult, volume)
      .def_property_readonly("bbox", [](const StoneResult& s) { return box_of(s.bbox); })
      RO3(StoneResult, inside) RO3(StoneResult, drop_distance) RO3(StoneResult, drop_event) RO3(StoneResult, drop_against)
      RO3(StoneResult, drop_against_container);
  pyb::class_<PairResult>(m, "PairResult")
      RO3(PairResult, a) RO3(PairResult, b) RO3(PairResult, relation) RO3(PairResult, intersection_volume)
      RO3(PairResult, witness);
  pyb::class_<Metrics>(m, "Metrics3d")
      RO3(Metrics, used_height) RO3(Metrics, floor_area) RO3(Metrics, container_volume) RO3(Metrics, volume_sum)
      RO3(Metrics, bbox_volume_sum) RO3(Metrics, rho_honest) RO3(Metrics, rho_container) RO3(Metrics, rho_bbox);
  pyb::class_<Certify3dCounts>(m, "Certify3dCounts")
      RO3(Certify3dCounts, stones) RO3(Certify3dCounts, pairs_checked) RO3(Certify3dCounts, overlapping_pairs)
      RO3(Certify3dCounts, touching_pairs) RO3(Certify3dCounts, outside) RO3(Certify3dCounts, invalid)
      RO3(Certify3dCounts, not_rigid);
  pyb::class_<Certify3dReport>(m, "Certify3dReport", "the result of certify3d (certify3d.hpp; docs/certify3d.md)")
      RO3(Certify3dReport, feasible) RO3(Certify3dReport, numbers) RO3(Certify3dReport, container_is_mesh)
      RO3(Certify3dReport, container_mesh)
      .def_property_readonly("container_box", [](const Certify3dReport& r) { return box_of(r.container_box); })
      RO3(Certify3dReport, stones) RO3(Certify3dReport, pairs) RO3(Certify3dReport, metrics)
      RO3(Certify3dReport, pairs_checked) RO3(Certify3dReport, counts)
      .def("to_json", [](const Certify3dReport& r) { return dump(to_json(r)); }, "the CLI's JSON document (byte-identical)")
      .def("text", [](const Certify3dReport& r) { return to_text(r); }, "the CLI's --format text output")
      .def("__repr__", [](const Certify3dReport& r) {
        return std::string("Certify3dReport(feasible=") + (r.feasible ? "True" : "False") + ", stones=" +
               std::to_string(r.stones.size()) + ", pairs=" + std::to_string(r.pairs.size()) + ")";
      });
}

PACKORACLE_PY_BIND(geometry3d) {
  using namespace packoracle;
  using namespace packoracle::py;
  m.def("_read_mesh_file", [](const std::string& path, const std::string& numbers) {
    const NumberModel model = model_of(numbers);
    return released([&] { return read_mesh(path, model); });
  });
  m.def("_read_mesh_text", [](const std::string& text, const std::string& format, const std::string& source,
                              const std::string& numbers) {
    const NumberModel model = model_of(numbers);
    return released([&] { return read_mesh_text(text, format, source, model); });
  });
  m.def("_mesh_check", [](const Mesh& mesh, bool require_simple) {
    MeshCheckOptions o;
    o.require_simple = require_simple;
    return released([&] { return check_mesh(mesh, o); });
  });
  auto run = [](const Scene& scene, unsigned jobs) {
    Certify3dOptions o;
    o.jobs = jobs;
    return certify3d(scene, o);
  };
  m.def("_certify3d_file", [run](const std::string& path, const std::string& numbers, unsigned jobs) {
    const NumberModel model = model_of(numbers);
    return released([&] { return run(read_scene(path, model), jobs); });
  });
  m.def("_certify3d_doc", [run](const std::string& text, const std::string& base_dir, const std::string& numbers, unsigned jobs) {
    const NumberModel model = model_of(numbers);
    return released([&] { return run(read_scene_json(parse_json_exact(text, "<scene>"), base_dir, model), jobs); });
  });
}
