// `packoracle diff3d PEER_SCENE.json [--reference SCENE.json] [--jobs N] [--numbers ...]` (issue #10;
// docs/stability.md §diff3d): a physics peer's settled scene judged exactly. Exit 0 at rest (no
// overlap, every drop 0, all inside and valid), 1 not at rest, 3 invalid input.
#include "packoracle/diff3d_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

void add_diff3d_command(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string scene, reference, output = "-", numbers = "decimal", reference_numbers;
    unsigned jobs = 1;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "diff3d", "Judge a physics peer's settled scene exactly: interpenetration volumes, drop still available, pose differences");
  sub->add_option("SCENE", opts->scene, "the peer's scene JSON (docs/certify3d.md), - for stdin")->required();
  sub->add_option("--reference", opts->reference, "reference scene (e.g. packoracle settle -o): per-stone exact pose differences");
  sub->add_option("--reference-numbers", opts->reference_numbers, "number model of the reference (default: decimal)")
      ->check(CLI::IsMember({"decimal", "binary64", "binary32"}));
  sub->add_option("--jobs", opts->jobs, "threads (output is identical for every value)")->check(CLI::Range(1u, 256u));
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const Scene peer = read_scene(opts->scene, parse_number_model(opts->numbers));
      std::optional<Scene> ref;
      if (!opts->reference.empty())
        ref = read_scene(opts->reference, parse_number_model(opts->reference_numbers.empty() ? "decimal" : opts->reference_numbers));
      const Diff3dReport rep = diff3d(peer, ref ? &*ref : nullptr, opts->jobs);
      write_text_file(opts->output, dump(to_json(rep, peer, ref ? &*ref : nullptr)));
      return rep.at_rest ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace packoracle::cli
