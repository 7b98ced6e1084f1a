// `packoracle certify3d SCENE.json [--format json|text] [--jobs N] [--numbers ...]` (issue #4):
// exact certification of a 3D stone packing; exit 0 feasible, 1 infeasible, 3 invalid input.
#include <thread>

#include "packoracle/certify3d_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

void add_certify3d_command(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string scene, output = "-", format = "json", numbers = "decimal";
    unsigned jobs = 1;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "certify3d", "Certify a 3D stone packing exactly: validity, volumes, containment, pairwise overlap, drop distances, densities");
  sub->add_option("SCENE", opts->scene, "scene JSON (docs/certify3d.md), - for stdin")->required();
  sub->add_option("--format", opts->format, "json (default) or text")->check(CLI::IsMember({"json", "text"}));
  sub->add_option("--jobs", opts->jobs, "threads (output is identical for every value)")->check(CLI::Range(1u, 256u));
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      const Scene scene = read_scene(opts->scene, model);
      Certify3dOptions o;
      o.jobs = opts->jobs;
      const Certify3dReport rep = certify3d(scene, o);
      write_text_file(opts->output, opts->format == "text" ? to_text(rep) : dump(to_json(rep)));
      return rep.feasible ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace packoracle::cli
