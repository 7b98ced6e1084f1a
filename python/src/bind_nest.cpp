// Python bindings of the exact reference nester (issue #9 "the later nest"; nest.hpp, nest_json.hpp):
// packoracle.nest(instance, ...) -> NestResult with the fields of nest::NestResult. The instance is
// read by the CLI's reader (nest::read_instance) and to_json() is `packoracle nest` stdout byte for
// byte. The kernel runs with the GIL released.
#include "packoracle/layout_formats.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest_json.hpp"
#include "python/src/pybind_common.hpp"

namespace packoracle::py {
namespace {

using namespace pybind11::literals;

// The typed result plus the instance it was nested from (the writers need both).
struct NestRun : nest::NestResult {
  nest::Instance instance;
};

#define RON(T, f) .def_readonly(#f, &T::f)

}  // namespace
}  // namespace packoracle::py

PACKORACLE_PY_BIND(nest) {
  using namespace packoracle;
  using namespace packoracle::py;
  namespace n = packoracle::nest;
  pyb::enum_<certify::LayoutKind>(m, "LayoutKind")
      .value("strip", certify::LayoutKind::strip).value("sheet", certify::LayoutKind::sheet)
      .value("bins", certify::LayoutKind::bins);
  pyb::enum_<n::Rule>(m, "NestRule").value("yx", n::Rule::yx).value("xy", n::Rule::xy);
  pyb::enum_<n::Mode>(m, "NestMode").value("bottom_left", n::Mode::bottom_left).value("boundary", n::Mode::boundary);
  pyb::enum_<n::OrderKind>(m, "OrderKind")
      .value("area", n::OrderKind::area).value("perimeter", n::OrderKind::perimeter)
      .value("bbox_area", n::OrderKind::bbox_area).value("longest_edge", n::OrderKind::longest_edge)
      .value("shuffle", n::OrderKind::shuffle);
  pyb::enum_<n::UnplacedReason>(m, "UnplacedReason")
      .value("no_fit", n::UnplacedReason::no_fit).value("undecided", n::UnplacedReason::undecided)
      .value("not_tried", n::UnplacedReason::not_tried);
  pyb::class_<n::Options>(m, "NestOptions", "the options echoed in a NestResult")
      RON(n::Options, rule) RON(n::Options, spacing) RON(n::Options, margin) RON(n::Options, orders)
      RON(n::Options, seed) RON(n::Options, jobs) RON(n::Options, time_limit) RON(n::Options, angle_bits)
      RON(n::Options, mode) RON(n::Options, kappa) RON(n::Options, tolerance);
  pyb::class_<n::PlacedPart>(m, "PlacedPart")
      RON(n::PlacedPart, item) RON(n::PlacedPart, copy) RON(n::PlacedPart, rotation_deg) RON(n::PlacedPart, exact_angle)
      RON(n::PlacedPart, cos_t) RON(n::PlacedPart, sin_t) RON(n::PlacedPart, translation) RON(n::PlacedPart, container)
      RON(n::PlacedPart, dimension) RON(n::PlacedPart, placed) RON(n::PlacedPart, by_boundary);
  pyb::class_<n::UnplacedPart>(m, "UnplacedPart")
      RON(n::UnplacedPart, item) RON(n::UnplacedPart, copy) RON(n::UnplacedPart, reason);
  pyb::class_<n::OrderSummary>(m, "OrderSummary")
      RON(n::OrderSummary, index) RON(n::OrderSummary, kind) RON(n::OrderSummary, seed) RON(n::OrderSummary, complete)
      RON(n::OrderSummary, placed) RON(n::OrderSummary, placed_area) RON(n::OrderSummary, strip_length)
      RON(n::OrderSummary, bins_used);
  pyb::class_<n::Stats>(m, "NestStats")
      RON(n::Stats, steps) RON(n::Stats, rotations_tried) RON(n::Stats, rotations_pruned) RON(n::Stats, feasible_calls)
      RON(n::Stats, nfp_computed) RON(n::Stats, nfp_reused) RON(n::Stats, obstacles_skipped)
      RON(n::Stats, undecided_candidates) RON(n::Stats, boundary_candidates) RON(n::Stats, boundary_placements)
      RON(n::Stats, boundary_fallbacks) RON(n::Stats, rim_full_skips);
  pyb::class_<NestRun>(m, "NestResult", "the typed result of nest (nest.hpp; docs/nest.md)")
      RON(NestRun, kind) RON(NestRun, rule) RON(NestRun, options) RON(NestRun, placements) RON(NestRun, unplaced)
      RON(NestRun, complete) RON(NestRun, budget_exhausted) RON(NestRun, chosen_order) RON(NestRun, orders)
      RON(NestRun, bins) RON(NestRun, placed_area) RON(NestRun, container_area) RON(NestRun, utilization)
      RON(NestRun, strip_length) RON(NestRun, strip_height) RON(NestRun, density) RON(NestRun, stats)
      RON(NestRun, report) RON(NestRun, max_angle_error_bound)
      .def_property_readonly("instance_path", [](const NestRun& r) { return r.instance.path; })
      .def("to_json", [](const NestRun& r) { return dump(n::to_json(r, r.instance)); },
           "the `packoracle nest` stdout document (byte-identical)")
      .def("layout_document", [](const NestRun& r, size_t bin) { return dump(n::to_layout_document(r, r.instance, bin)); },
           "bin"_a = 0, "packoracle's layout document of one bin (what `nest -o` writes; certify reads it back)")
      .def("jagua_solution", [](const NestRun& r) { return n::to_jagua_solution(r, r.instance); },
           "the jagua-rs/sparrow solution (`nest --jagua-out`; jagua instances only)")
      .def("write_svg", [](const NestRun& r, const std::string& path) { n::write_svg(r, path); }, "path"_a)
      .def("__repr__", [](const NestRun& r) {
        return "NestResult(placed=" + std::to_string(r.placements.size()) + ", unplaced=" + std::to_string(r.unplaced.size()) +
               ", utilization=" + to_string(r.utilization) +
               (r.strip_length ? ", strip_length=" + to_string(*r.strip_length) : std::string()) + ")";
      });

  // path: the instance file; rule "" = the default; spacing / margin / tolerance already exact (read
  // under `numbers` as the CLI's --spacing / --margin / --tolerance; kappa as --kappa, exactly).
  m.def("_nest_file", [](const std::string& path, const std::string& input_format, const std::string& numbers,
                         const std::string& rule, const Rational& spacing, const Rational& margin, int orders,
                         unsigned long long seed, int jobs, double budget, int angle_bits, const std::string& mode,
                         const Rational& kappa, const std::optional<Rational>& tolerance, const std::string& source) {
    const NumberModel model = model_of(numbers);
    const certify::InputFormat format = certify::parse_input_format(input_format);
    if (!rule.empty() && rule != "xy" && rule != "yx")
      throw Error(ErrorCode::invalid_argument, "rule must be \"xy\" or \"yx\", not \"" + rule + "\"");
    if (orders < 1 || orders > 100000) throw Error(ErrorCode::invalid_argument, "orders must be in 1..100000");
    if (jobs < 1 || jobs > 256) throw Error(ErrorCode::invalid_argument, "jobs must be in 1..256");
    if (angle_bits < 4 || angle_bits > 200) throw Error(ErrorCode::invalid_argument, "angle_bits must be in 4..200");
    if (!(budget >= 0)) throw Error(ErrorCode::invalid_argument, "budget must be >= 0");
    if (mode != "bottom-left" && mode != "boundary")
      throw Error(ErrorCode::invalid_argument, "mode must be \"bottom-left\" or \"boundary\", not \"" + mode + "\"");
    n::Options opt;
    if (rule == "xy") opt.rule = n::Rule::xy;
    if (rule == "yx") opt.rule = n::Rule::yx;
    opt.spacing = apply_number_model(spacing, model);
    opt.margin = apply_number_model(margin, model);
    opt.orders = orders;
    opt.seed = seed;
    opt.jobs = jobs;
    opt.time_limit = budget;
    opt.angle_bits = angle_bits;
    opt.mode = mode == "boundary" ? n::Mode::boundary : n::Mode::bottom_left;
    opt.kappa = kappa;  // nest() refuses kappa < 0, tolerance < 0 and tolerance outside boundary mode
    if (tolerance) opt.tolerance = apply_number_model(*tolerance, model);
    return released([&] {
      NestRun run;
      run.instance = n::read_instance(path, format, model);
      if (!source.empty()) {  // a dict document: named as given, not by its temporary file
        if (run.instance.layout.instance_path == run.instance.path) run.instance.layout.instance_path = source;
        run.instance.path = source;
      }
      static_cast<n::NestResult&>(run) = n::nest(run.instance.layout, opt);
      return run;
    });
  });
}
