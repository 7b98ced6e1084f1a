// `packoracle nest INSTANCE -o LAYOUT [--jagua-out SOLUTION] [--svg FILE]` (issue #8; docs/nest.md):
// the exact reference nester. Exit 0: every demanded part placed; 1: some part could not be placed
// (all tried); 4: the nest budget (--budget) stopped it before every part was tried.
#include <chrono>
#include <iostream>
#include <mutex>

#include "packoracle/layout_formats.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

struct NestOpts {
  std::string input, output, jagua_out, svg, input_format = "auto", numbers = "decimal", rule;
  std::string spacing = "0", margin = "0", mode = "bottom-left", kappa = "1/4", tolerance;  // empty: not given
  int orders = 1, jobs = 1, angle_bits = 24;
  unsigned long long seed = 1;
  double budget = 0;
  bool quiet = false;
};

std::string layout_path_for_bin(const std::string& path, size_t bin) {
  const std::string suffix = ".json";
  const std::string tag = ".bin" + std::to_string(bin);
  if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size()) + tag + suffix;
  return path + tag;
}

ExitCode run_nest(const NestOpts& o) {
  const NumberModel m = parse_number_model(o.numbers);
  const nest::Instance inst = nest::read_instance(o.input, certify::parse_input_format(o.input_format), m);
  nest::Options opt;
  if (o.rule == "xy") opt.rule = nest::Rule::xy;
  if (o.rule == "yx") opt.rule = nest::Rule::yx;
  opt.spacing = apply_number_model(parse_exact(o.spacing), m);
  opt.margin = apply_number_model(parse_exact(o.margin), m);
  opt.orders = o.orders;
  opt.jobs = o.jobs;
  opt.seed = o.seed;
  opt.time_limit = o.budget;
  opt.angle_bits = o.angle_bits;
  opt.mode = o.mode == "boundary" ? nest::Mode::boundary : nest::Mode::bottom_left;
  opt.kappa = parse_exact(o.kappa);
  if (!o.tolerance.empty()) opt.tolerance = apply_number_model(parse_exact(o.tolerance), m);
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex mu;
  if (!o.quiet)
    opt.progress = [&](int order, long placed, long total, const Rational& u) {
      std::lock_guard<std::mutex> g(mu);
      std::cerr << "nest: order " << order << ": " << placed << "/" << total << " placed, U " << to_double(u) << "\n";
    };
  const nest::NestResult r = nest::nest(inst.layout, opt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const nest::OrderSummary& s : r.orders)
    if (s.seed) std::cerr << "nest: order " << s.index << " is a shuffle with seed " << *s.seed << "\n";
  if (!o.quiet)
    std::cerr << "nest: chosen order " << r.chosen_order << " (" << nest::to_string(r.orders[r.chosen_order].kind) << "), "
              << r.placements.size() << " placed, U " << to_double(r.utilization)
              << (r.strip_length ? ", strip length " + std::to_string(to_double(*r.strip_length)) : std::string())
              << ", certificate " << certify::to_string(r.report.verdict) << ", " << secs << " s\n";
  if (!o.output.empty()) {
    if (r.kind == certify::LayoutKind::bins) {
      for (size_t b = 0; b < r.layout.containers.size(); ++b)
        write_text_file(layout_path_for_bin(o.output, b), dump(nest::to_layout_document(r, inst, b)));
    } else {
      write_text_file(o.output, dump(nest::to_layout_document(r, inst)));
    }
  }
  if (!o.jagua_out.empty()) write_text_file(o.jagua_out, nest::to_jagua_solution(r, inst));
  if (!o.svg.empty()) nest::write_svg(r, o.svg);
  write_text_file("-", dump(nest::to_json(r, inst)));
  if (!r.complete) return ExitCode::undecided;
  return r.unplaced.empty() ? ExitCode::ok : ExitCode::negative;
}

}  // namespace

void add_nest_command(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<NestOpts>();
  CLI::App* sub = app.add_subcommand("nest", "Exact reference nester: bottom-left fill over the closed feasible set (issue #8)");
  sub->add_option("INSTANCE", o->input, "instance: jagua-rs/sparrow (SPP/BPP), Frahan fixture, packoracle layout")->required();
  sub->add_option("-o,--output", o->output, "write packoracle's layout document (bins: one file per bin, NAME.binK.json)");
  sub->add_option("--jagua-out", o->jagua_out, "write the jagua-rs/sparrow solution (ExtSPSolution / ExtBPSolution)");
  sub->add_option("--svg", o->svg, "write an SVG picture of the layout");
  sub->add_option("--input-format", o->input_format, "auto (default), packoracle, jagua, frahan")
      ->check(CLI::IsMember({"auto", "packoracle", "jagua", "frahan"}));
  add_numbers_option(sub, o->numbers);
  sub->add_option("--rule", o->rule, "lexicographic rule for p*: xy (strip default) or yx (sheet/bins default)")
      ->check(CLI::IsMember({"xy", "yx"}));
  sub->add_option("--mode", o->mode, "placement rule: bottom-left (default) or boundary (rim contact, docs/nest.md §9)")
      ->check(CLI::IsMember({"bottom-left", "boundary"}));
  sub->add_option("--kappa", o->kappa, "boundary mode: accept when contact >= kappa * min(part perimeter, rim length) (exact; default 1/4)");
  sub->add_option("--tolerance", o->tolerance,
                  "boundary mode: a part edge with both ends within tau of a rim edge's line is in contact (exact; default 0)");
  sub->add_option("--spacing", o->spacing, "clearance between parts (exact; default 0)");
  sub->add_option("--margin", o->margin, "clearance to the container boundary (exact; default 0)");
  sub->add_option("--orders", o->orders, "K orders (multi-start): area, perimeter, bbox area, longest edge, then shuffles")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--seed", o->seed, "base seed of the shuffled orders (order k >= 4 uses seed + k - 4; default 1)");
  sub->add_option("--jobs", o->jobs, "threads over the orders (output is byte-identical for every value)")->check(CLI::Range(1, 256));
  sub->add_option("--budget", o->budget, "nest time budget in seconds (0 = none): best layout so far, \"complete\": false, exit 4")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--angle-bits", o->angle_bits, "non-quarter angles: t = tan(theta/2) rounded to 2^-bits (default 24)")
      ->check(CLI::Range(4, 200));
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  sub->callback([o, &runner] { runner.action = [o]() { return run_nest(*o); }; });
}

}  // namespace packoracle::cli
