// `packoracle settle` / `stability` (issue #10; docs/stability.md).
//   settle SCENE.json [--order lowest-first|input] [--max-rounds N] [-o SETTLED.json]: the exact
//     drop-to-contact fixpoint; exit 0 fixpoint, 1 the scene had overlapping stones (left in place),
//     4 --max-rounds reached (the scene so far is still written), 3 invalid input.
//   stability SCENE.json --friction MU [--density RHO] [--fixed ID,...]: exit 0 admissible,
//     1 not admissible (exact Farkas certificate), 4 undecided.
#include <filesystem>

#include "packoracle/settle3d_json.hpp"
#include "packoracle/stability3d_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

void add_settle(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string scene, output, report = "-", order = "lowest-first", numbers = "decimal";
    std::size_t max_rounds = 1000;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("settle", "Exact drop-to-contact settle (translation only): rounds of exact vertical drops until none moves");
  sub->add_option("SCENE", opts->scene, "scene JSON (docs/certify3d.md), - for stdin")->required();
  sub->add_option("--order", opts->order, "lowest-first (default: by current min z) or input")
      ->check(CLI::IsMember({"lowest-first", "input"}));
  sub->add_option("--max-rounds", opts->max_rounds, "give up (exit 4) after N rounds")->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
  sub->add_option("-o,--output", opts->output, "write the settled scene document (exact translations) here");
  sub->add_option("--report", opts->report, "report file (- = stdout, default)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      Scene scene = read_scene(opts->scene, parse_number_model(opts->numbers));
      SettleOptions o;
      o.order = opts->order == "input" ? SettleOrder::input : SettleOrder::lowest_first;
      o.max_rounds = opts->max_rounds;
      const SettleReport rep = settle(scene, o);
      if (!opts->output.empty()) {
        const std::string dir = std::filesystem::path(opts->output).parent_path().string();
        write_text_file(opts->output, dump(scene_document(scene, dir)));
      }
      write_text_file(opts->report, dump(to_json(rep, scene)));
      if (!rep.fixpoint) return ExitCode::undecided;
      return rep.overlaps_at_start.empty() ? ExitCode::ok : ExitCode::negative;
    };
  });
}

void add_stability(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string scene, output = "-", friction, density = "1", fixed, numbers = "decimal";
    unsigned facets = 8;
    double lp_time = 0;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("stability", "Exact rigid-block equilibrium verdict of a pile (inscribed / circumscribed friction pyramids)");
  sub->add_option("SCENE", opts->scene, "scene JSON (docs/certify3d.md), - for stdin")->required();
  sub->add_option("--friction", opts->friction, "Coulomb friction coefficient mu (exact decimal or p/q)")->required();
  sub->add_option("--density", opts->density, "mass = density x exact volume (default 1)");
  sub->add_option("--fixed", opts->fixed, "comma-separated ids of fixed stones (floor and walls are always fixed)");
  sub->add_option("--facets", opts->facets, "generators per friction pyramid (even, 4..64; default 8)");
  sub->add_option("--lp-time-limit", opts->lp_time, "seconds per LP solve (0 = none): a limit gives undecided");
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const Scene scene = read_scene(opts->scene, parse_number_model(opts->numbers));
      StabilityOptions o;
      o.friction = parse_exact(opts->friction);
      o.density = parse_exact(opts->density);
      o.facets = opts->facets;
      o.time_limit_seconds = opts->lp_time;
      std::string f = opts->fixed;
      for (std::size_t pos = 0; !f.empty();) {
        const std::size_t comma = f.find(',', pos);
        o.fixed.push_back(f.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
        if (comma == std::string::npos) break;
        pos = comma + 1;
      }
      const StabilityReport rep = stability(scene, o);
      write_text_file(opts->output, dump(to_json(rep, scene, o)));
      return rep.verdict == StabilityVerdict::admissible ? ExitCode::ok
             : rep.verdict == StabilityVerdict::not_admissible ? ExitCode::negative : ExitCode::undecided;
    };
  });
}

}  // namespace

void add_settle_commands(CLI::App& app, Runner& runner) {
  add_settle(app, runner);
  add_stability(app, runner);
}

}  // namespace packoracle::cli
