// Python bindings of the 2D certifier (issue #3 / #9): certify::Report and its typed records, with
// the same fields as the C++ values (include/packoracle/certify2d.hpp). Layouts are read by the
// CLI's readers (layout_formats.hpp) from a file or from a document; the kernel runs GIL-free.
#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"
#include "packoracle/layout_formats.hpp"
#include "python/src/pybind_common.hpp"

namespace packoracle::py {
namespace {

using namespace pybind11::literals;
namespace c = packoracle::certify;

template <class V>
void add_kind(pyb::class_<V>& cls, c::ViolationKind k) {
  cls.def_property_readonly("kind", [k](const V&) { return std::string(c::to_string(k)); }, "the record's kind (JSON name)");
}

#define RO(cls, T, f) .def_readonly(#f, &T::f)

void bind_enums(pyb::module_& m) {
  pyb::enum_<c::Verdict>(m, "Verdict")
      .value("feasible", c::Verdict::feasible)
      .value("infeasible", c::Verdict::infeasible)
      .value("undecided", c::Verdict::undecided);
  pyb::enum_<c::CheckStatus>(m, "CheckStatus")
      .value("passed", c::CheckStatus::pass)  // `pass` is a Python keyword
      .value("fail", c::CheckStatus::fail)
      .value("undecided", c::CheckStatus::undecided)
      .value("not_checkable", c::CheckStatus::not_checkable)
      .value("not_requested", c::CheckStatus::not_requested)
      .value("allowed", c::CheckStatus::allowed);
  pyb::enum_<c::DemandRule>(m, "DemandRule").value("exact", c::DemandRule::exact).value("at_most", c::DemandRule::at_most);
  pyb::enum_<c::Touching>(m, "Touching").value("allowed", c::Touching::allowed).value("forbidden", c::Touching::forbidden);
  pyb::enum_<NumberModel>(m, "NumberModel")
      .value("decimal", NumberModel::decimal)
      .value("binary64", NumberModel::binary64)
      .value("binary32", NumberModel::binary32);
  pyb::enum_<c::UndecidedCheck>(m, "UndecidedCheck")
      .value("containment", c::UndecidedCheck::containment)
      .value("in_hole", c::UndecidedCheck::in_hole)
      .value("quality_zone", c::UndecidedCheck::quality_zone)
      .value("margin", c::UndecidedCheck::margin)
      .value("overlap", c::UndecidedCheck::overlap)
      .value("clearance", c::UndecidedCheck::clearance);
}

void bind_records(pyb::module_& m) {
  pyb::class_<c::Enclosure>(m, "Enclosure", "rigorous bounds lower ≤ true value ≤ upper (non-quarter-turn rotations)")
      RO(, c::Enclosure, lower) RO(, c::Enclosure, upper)
      .def("__repr__", [](const c::Enclosure& e) { return "Enclosure(" + to_string(e.lower) + ", " + to_string(e.upper) + ")"; });
  auto demand = pyb::class_<c::DemandViolation>(m, "DemandViolation")
      RO(, c::DemandViolation, rule) RO(, c::DemandViolation, item_id) RO(, c::DemandViolation, required)
      RO(, c::DemandViolation, placed).def_property_readonly("missing", &c::DemandViolation::missing);
  add_kind(demand, c::ViolationKind::demand);
  auto stock = pyb::class_<c::StockViolation>(m, "StockViolation")
      RO(, c::StockViolation, bin_id) RO(, c::StockViolation, stock) RO(, c::StockViolation, used);
  add_kind(stock, c::ViolationKind::stock);
  auto orient = pyb::class_<c::OrientationViolation>(m, "OrientationViolation")
      RO(, c::OrientationViolation, item) RO(, c::OrientationViolation, item_id) RO(, c::OrientationViolation, rotation)
      RO(, c::OrientationViolation, rotation_mod_360) RO(, c::OrientationViolation, allowed);
  add_kind(orient, c::ViolationKind::orientation);
  auto outside = pyb::class_<c::OutsideViolation>(m, "OutsideViolation")
      RO(, c::OutsideViolation, item) RO(, c::OutsideViolation, item_id) RO(, c::OutsideViolation, bin)
      RO(, c::OutsideViolation, area_outside) RO(, c::OutsideViolation, witness);
  add_kind(outside, c::ViolationKind::outside_container);
  auto hole = pyb::class_<c::HoleViolation>(m, "HoleViolation")
      RO(, c::HoleViolation, item) RO(, c::HoleViolation, item_id) RO(, c::HoleViolation, hole)
      RO(, c::HoleViolation, area) RO(, c::HoleViolation, witness);
  add_kind(hole, c::ViolationKind::in_hole);
  auto zone = pyb::class_<c::ZoneViolation>(m, "ZoneViolation")
      RO(, c::ZoneViolation, item) RO(, c::ZoneViolation, item_id) RO(, c::ZoneViolation, zone)
      RO(, c::ZoneViolation, zone_quality) RO(, c::ZoneViolation, min_quality) RO(, c::ZoneViolation, area)
      RO(, c::ZoneViolation, witness);
  add_kind(zone, c::ViolationKind::quality_zone);
  auto margin = pyb::class_<c::MarginViolation>(m, "MarginViolation")
      RO(, c::MarginViolation, item) RO(, c::MarginViolation, item_id) RO(, c::MarginViolation, distance2)
      RO(, c::MarginViolation, margin2);
  add_kind(margin, c::ViolationKind::margin);
  auto overlap = pyb::class_<c::OverlapViolation>(m, "OverlapViolation")
      RO(, c::OverlapViolation, items) RO(, c::OverlapViolation, item_ids) RO(, c::OverlapViolation, area)
      RO(, c::OverlapViolation, witness);
  add_kind(overlap, c::ViolationKind::overlap);
  auto touching = pyb::class_<c::TouchingViolation>(m, "TouchingViolation")
      RO(, c::TouchingViolation, items) RO(, c::TouchingViolation, item_ids) RO(, c::TouchingViolation, contact);
  add_kind(touching, c::ViolationKind::touching);
  auto clearance = pyb::class_<c::ClearanceViolation>(m, "ClearanceViolation")
      RO(, c::ClearanceViolation, items) RO(, c::ClearanceViolation, item_ids) RO(, c::ClearanceViolation, distance2)
      RO(, c::ClearanceViolation, spacing2);
  add_kind(clearance, c::ViolationKind::clearance);

  pyb::class_<c::Undecided>(m, "UndecidedRecord", "a check the enclosures could not decide")
      .def_property_readonly("check", [](const c::Undecided& u) { return u.check; })
      RO(, c::Undecided, items) RO(, c::Undecided, item_ids) RO(, c::Undecided, hole) RO(, c::Undecided, zone)
      RO(, c::Undecided, reason) RO(, c::Undecided, band) RO(, c::Undecided, clearance2);
  pyb::class_<c::InexactRotation>(m, "InexactRotation")
      RO(, c::InexactRotation, item) RO(, c::InexactRotation, item_id) RO(, c::InexactRotation, rotation)
      RO(, c::InexactRotation, enclosure_width) RO(, c::InexactRotation, displacement_bound);
  pyb::class_<c::Checks>(m, "Checks", "one status per check, in output order")
      RO(, c::Checks, shapes_valid) RO(, c::Checks, demand) RO(, c::Checks, orientation) RO(, c::Checks, containment)
      RO(, c::Checks, holes) RO(, c::Checks, quality_zones) RO(, c::Checks, overlap) RO(, c::Checks, touching)
      RO(, c::Checks, spacing) RO(, c::Checks, margin);
  pyb::class_<c::StripMetrics>(m, "StripMetrics")
      RO(, c::StripMetrics, length) RO(, c::StripMetrics, height) RO(, c::StripMetrics, density)
      RO(, c::StripMetrics, used_length);
  pyb::class_<c::Metrics>(m, "Metrics")
      RO(, c::Metrics, placed_count) RO(, c::Metrics, placed_area) RO(, c::Metrics, container_area)
      RO(, c::Metrics, utilization) RO(, c::Metrics, strip) RO(, c::Metrics, max_overlap_area)
      RO(, c::Metrics, union_area) RO(, c::Metrics, contained_count);
  pyb::class_<c::ClaimCheck>(m, "ClaimCheck")
      RO(, c::ClaimCheck, name) RO(, c::ClaimCheck, source) RO(, c::ClaimCheck, text) RO(, c::ClaimCheck, claimed_value)
      RO(, c::ClaimCheck, exact_value) RO(, c::ClaimCheck, digits) RO(, c::ClaimCheck, claimed_count)
      RO(, c::ClaimCheck, exact_count) RO(, c::ClaimCheck, agrees) RO(, c::ClaimCheck, note);
  pyb::class_<c::Options>(m, "CertifyOptions", "the options echoed in a Report")
      RO(, c::Options, numbers) RO(, c::Options, touching) RO(, c::Options, spacing) RO(, c::Options, margin)
      RO(, c::Options, mpfr_bits) RO(, c::Options, compute_union);
  pyb::class_<c::Figure>(m, "Figure", "the placed polygons and exact violation regions (what the SVG draws)")
      RO(, c::Figure, containers) RO(, c::Figure, placed) RO(, c::Figure, placed_container)
      RO(, c::Figure, overlap_regions) RO(, c::Figure, outside_regions) RO(, c::Figure, witnesses);
  pyb::class_<c::Report>(m, "Report", "the typed result of certify (certify2d.hpp; JSON schema docs/certify2d.md §6)")
      RO(, c::Report, verdict) RO(, c::Report, layout_name) RO(, c::Report, format) RO(, c::Report, instance)
      RO(, c::Report, options) RO(, c::Report, checks) RO(, c::Report, violations) RO(, c::Report, undecided)
      RO(, c::Report, inexact_rotations) RO(, c::Report, overlapping_pairs) RO(, c::Report, touching_pairs)
      RO(, c::Report, container_violations) RO(, c::Report, hole_violations) RO(, c::Report, clearance_violations)
      RO(, c::Report, demand_violations) RO(, c::Report, orientation_violations) RO(, c::Report, zone_violations)
      RO(, c::Report, undecided_checks) RO(, c::Report, candidate_pairs) RO(, c::Report, metrics) RO(, c::Report, claims)
      RO(, c::Report, figure)
      .def("to_json", [](const c::Report& r) { return dump(c::to_json(r)); },
           "the CLI's JSON document of this report (byte-identical to `packoracle certify` for one layout)")
      .def("text", [](const c::Report& r) { return c::text_summary(r); }, "the CLI's --format text summary")
      .def("__repr__", [](const c::Report& r) {
        return std::string("Report(verdict=") + c::to_string(r.verdict) + ", layout=" + r.layout_name +
               ", overlapping_pairs=" + std::to_string(r.overlapping_pairs) + ", touching_pairs=" +
               std::to_string(r.touching_pairs) + ", violations=" + std::to_string(r.violations.size()) + ")";
      });
}

struct CertifyArgs {
  std::optional<std::string> instance, layout_name;
  std::string input_format = "auto", numbers = "decimal", touching = "allowed";
  Rational spacing = 0, margin = 0;
  int mpfr_bits = 256;
  bool compute_union = true;
};

c::Options options_of(const CertifyArgs& a) {  // as cmd_certify.cpp make_options
  c::Options o;
  o.numbers = model_of(a.numbers);
  if (a.touching != "allowed" && a.touching != "forbidden")
    throw Error(ErrorCode::invalid_argument, "touching must be 'allowed' or 'forbidden', got '" + a.touching + "'");
  o.touching = a.touching == "forbidden" ? c::Touching::forbidden : c::Touching::allowed;
  o.spacing = apply_number_model(a.spacing, o.numbers);
  o.margin = apply_number_model(a.margin, o.numbers);
  if (o.spacing < 0 || o.margin < 0) throw Error(ErrorCode::invalid_argument, "spacing and margin must be >= 0");
  if (a.mpfr_bits < 64 || a.mpfr_bits > 100000) throw Error(ErrorCode::invalid_argument, "mpfr_bits must be in [64, 100000]");
  o.mpfr_bits = a.mpfr_bits;
  o.compute_union = a.compute_union;
  return o;
}

c::ReadRequest request_of(const std::string& path, const CertifyArgs& a) {
  c::ReadRequest rq;
  rq.layout_path = path;
  rq.instance_path = a.instance;
  rq.layout_name = a.layout_name;
  rq.format = c::parse_input_format(a.input_format);
  rq.numbers = model_of(a.numbers);
  return rq;
}

// One report per layout, as cmd_certify.cpp run_one (instance echoed when it is another file).
std::vector<c::Report> certify_all(const std::vector<c::Layout>& layouts, const std::string& path, const c::Options& o) {
  std::vector<c::Report> out;
  for (const c::Layout& L : layouts) {
    c::Report r = c::certify(L, o);
    if (!L.instance_path.empty() && L.instance_path != path) r.instance = L.instance_path;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace
}  // namespace packoracle::py

PACKORACLE_PY_BIND_ORDERED(0, certify_types) {
  packoracle::py::bind_enums(m);
  packoracle::py::bind_records(m);
}

PACKORACLE_PY_BIND(certify) {
  using namespace packoracle;
  using namespace packoracle::py;
  using namespace pybind11::literals;
  auto args = [](std::optional<std::string> instance, std::optional<std::string> layout_name, std::string input_format,
                 std::string numbers, std::string touching, Rational spacing, Rational margin, int mpfr_bits,
                 bool compute_union) {
    return CertifyArgs{instance, layout_name, input_format, numbers, touching, spacing, margin, mpfr_bits, compute_union};
  };
  m.def("_certify_file", [args](const std::string& path, std::optional<std::string> instance, std::optional<std::string> layout_name,
                                std::string input_format, std::string numbers, std::string touching, Rational spacing,
                                Rational margin, int mpfr_bits, bool compute_union) {
    const CertifyArgs a = args(instance, layout_name, input_format, numbers, touching, spacing, margin, mpfr_bits, compute_union);
    const certify::Options o = options_of(a);
    const certify::ReadRequest rq = request_of(path, a);
    return released([&] { return certify_all(certify::read_layouts(rq), path, o); });
  });
  m.def("_certify_doc", [args](const std::string& text, const std::string& source, std::optional<std::string> instance,
                               std::optional<std::string> layout_name, std::string input_format, std::string numbers,
                               std::string touching, Rational spacing, Rational margin, int mpfr_bits, bool compute_union) {
    const CertifyArgs a = args(instance, layout_name, input_format, numbers, touching, spacing, margin, mpfr_bits, compute_union);
    const certify::Options o = options_of(a);
    const certify::ReadRequest rq = request_of(source, a);
    return released([&] { return certify_all(certify::read_layouts(parse_json_exact(text, source), rq), source, o); });
  });
}
