// Python bindings of the exact settle and stability (issue #9 "the later settle/stability";
// settle3d.hpp, stability3d.hpp): SettleReport / StabilityReport with the fields of the C++ values,
// to_json() = `packoracle settle` / `packoracle stability` stdout byte for byte. Scenes are read by
// the CLI's readers (read_scene, read_scene_json). The kernels run with the GIL released.
#include "packoracle/scene3d.hpp"
#include "packoracle/scene3d_json.hpp"
#include "packoracle/settle3d.hpp"
#include "packoracle/settle_json.hpp"
#include "packoracle/stability3d.hpp"
#include "packoracle/stability_json.hpp"
#include "python/src/pybind_common.hpp"

namespace packoracle::py {
namespace {

using namespace pybind11::literals;

// The typed reports plus what their writers need (the settled scene; the scene and options).
struct SettleRun : SettleReport {
  Scene scene;
};
struct StabilityRun : StabilityReport {
  Scene scene;
  StabilityOptions options;
};

Scene load_scene(const std::string& path_or_text, bool is_doc, const std::string& base_dir, NumberModel model) {
  if (!is_doc) return read_scene(path_or_text, model);
  return read_scene_json(parse_json_exact(path_or_text, "<scene>"), base_dir, model);
}

#define ROS(T, f) .def_readonly(#f, &T::f)

}  // namespace
}  // namespace packoracle::py

PACKORACLE_PY_BIND(settle) {
  using namespace packoracle;
  using namespace packoracle::py;
  pyb::enum_<ContactOther>(m, "ContactOther")
      .value("stone", ContactOther::stone).value("floor", ContactOther::floor).value("wall", ContactOther::wall)
      .value("ceiling", ContactOther::ceiling).value("container", ContactOther::container);
  pyb::enum_<ContactKind>(m, "ContactKind")
      .value("point", ContactKind::point).value("segment", ContactKind::segment).value("polygon", ContactKind::polygon);
  pyb::class_<Contact>(m, "Contact", "one exact contact feature (settle3d.hpp): normal exact, not normalised")
      ROS(Contact, a) ROS(Contact, other) ROS(Contact, b) ROS(Contact, wall) ROS(Contact, kind) ROS(Contact, points)
      ROS(Contact, normal_known) ROS(Contact, normal);
  pyb::class_<SettleStone>(m, "SettleStone")
      ROS(SettleStone, id) ROS(SettleStone, drop) ROS(SettleStone, translation) ROS(SettleStone, overlapping)
      ROS(SettleStone, final_drop);
  pyb::class_<SettleRun>(m, "SettleReport", "the typed result of settle (settle3d.hpp; docs/stability.md)")
      ROS(SettleRun, fixpoint) ROS(SettleRun, rounds) ROS(SettleRun, moved_per_round) ROS(SettleRun, stones)
      ROS(SettleRun, contacts) ROS(SettleRun, overlaps_at_start)
      .def("to_json", [](const SettleRun& r) { return dump(to_json(r, r.scene)); },
           "the `packoracle settle` report (byte-identical)")
      .def("scene_document", [](const SettleRun& r, std::optional<std::string> out_dir) {
             return dump(scene_document(r.scene, out_dir));
           }, "out_dir"_a = pyb::none(),
           "the settled scene document (`settle -o`); mesh paths relative to out_dir (None: as in the input)")
      .def("__repr__", [](const SettleRun& r) {
        return std::string("SettleReport(fixpoint=") + (r.fixpoint ? "True" : "False") + ", rounds=" +
               std::to_string(r.rounds) + ", stones=" + std::to_string(r.stones.size()) + ")";
      });

  pyb::enum_<StabilityVerdict>(m, "StabilityVerdict")
      .value("admissible", StabilityVerdict::admissible).value("not_admissible", StabilityVerdict::not_admissible)
      .value("undecided", StabilityVerdict::undecided);
  pyb::class_<StabilityOptions>(m, "StabilityOptions")
      ROS(StabilityOptions, friction) ROS(StabilityOptions, density) ROS(StabilityOptions, fixed)
      ROS(StabilityOptions, facets) ROS(StabilityOptions, time_limit_seconds);
  pyb::class_<StoneBalance>(m, "StoneBalance")
      ROS(StoneBalance, id) ROS(StoneBalance, fixed) ROS(StoneBalance, mass) ROS(StoneBalance, com)
      ROS(StoneBalance, support_points) ROS(StoneBalance, com_over_support) ROS(StoneBalance, support_hull)
      ROS(StoneBalance, witness_edge);
  pyb::class_<PyramidLp>(m, "PyramidLp", "one exact LP of the pyramid relaxation: lambda (feasible) or farkas")
      ROS(PyramidLp, solved) ROS(PyramidLp, feasible) ROS(PyramidLp, verified) ROS(PyramidLp, objective)
      ROS(PyramidLp, lambda) .def_readonly("lambda_", &PyramidLp::lambda) ROS(PyramidLp, farkas) ROS(PyramidLp, seconds);
  pyb::class_<LocalForce>(m, "LocalForce", "an exact force ON the stone at contacts[contact].points[point]")
      ROS(LocalForce, contact) ROS(LocalForce, point) ROS(LocalForce, force);
  pyb::class_<StoneVerdict>(m, "StoneVerdict",
                            "a free stone's local equilibrium, the others held fixed (docs/stability.md, per-stone)")
      ROS(StoneVerdict, verdict) ROS(StoneVerdict, from_pile) ROS(StoneVerdict, columns) ROS(StoneVerdict, forces)
      ROS(StoneVerdict, farkas) ROS(StoneVerdict, reason);
  pyb::class_<StabilityRun>(m, "StabilityReport", "the typed result of stability (stability3d.hpp; docs/stability.md)")
      ROS(StabilityRun, verdict) ROS(StabilityRun, reason) ROS(StabilityRun, stones) ROS(StabilityRun, contacts)
      ROS(StabilityRun, free_stones) ROS(StabilityRun, rows) ROS(StabilityRun, columns) ROS(StabilityRun, inscribed)
      ROS(StabilityRun, circumscribed) ROS(StabilityRun, forces) ROS(StabilityRun, mu_in_sq) ROS(StabilityRun, mu_out_sq)
      ROS(StabilityRun, options) ROS(StabilityRun, stone_verdicts) ROS(StabilityRun, farkas_stones)
      .def("to_json", [](const StabilityRun& r) { return dump(to_json(r, r.scene, r.options)); },
           "the `packoracle stability` document (byte-identical)")
      .def("__repr__", [](const StabilityRun& r) {
        return std::string("StabilityReport(verdict=") + to_string(r.verdict) + ")";
      });
}

PACKORACLE_PY_BIND(settle_run) {
  using namespace packoracle;
  using namespace packoracle::py;
  // scene: a path (is_doc false) or the scene's JSON text with base_dir for its mesh paths.
  m.def("_settle", [](const std::string& scene, bool is_doc, const std::string& base_dir, const std::string& numbers,
                      const std::string& order, std::size_t max_rounds) {
    const NumberModel model = model_of(numbers);
    SettleOptions o;
    if (order != "lowest-first" && order != "input")
      throw Error(ErrorCode::invalid_argument, "order must be \"lowest-first\" or \"input\", not \"" + order + "\"");
    o.order = order == "input" ? SettleOrder::input : SettleOrder::lowest_first;
    if (max_rounds < 1 || max_rounds > 1000000) throw Error(ErrorCode::invalid_argument, "max_rounds must be in 1..1000000");
    o.max_rounds = max_rounds;
    return released([&] {
      SettleRun run;
      run.scene = load_scene(scene, is_doc, base_dir, model);
      static_cast<SettleReport&>(run) = settle(run.scene, o);
      return run;
    });
  });
  m.def("_stability", [](const std::string& scene, bool is_doc, const std::string& base_dir, const std::string& numbers,
                         const Rational& friction, const Rational& density, std::vector<std::string> fixed,
                         unsigned facets, double lp_time_limit) {
    const NumberModel model = model_of(numbers);
    StabilityRun run;
    run.options.friction = friction;
    run.options.density = density;
    run.options.fixed = std::move(fixed);
    run.options.facets = facets;
    run.options.time_limit_seconds = lp_time_limit;
    return released([&] {
      run.scene = load_scene(scene, is_doc, base_dir, model);
      static_cast<StabilityReport&>(run) = stability(run.scene, run.options);
      return std::move(run);
    });
  });
}
