// `packoracle pack3d voxel STONES.json --voxel v [options] -o SCENE.json` (issue #11 §2.2–2.4;
// docs/pack3d.md). Exit 0: every stone placed and certified; 1: some stones unplaced (listed);
// 4: --time-limit or --max-rounds reached (the scene so far is written); 3: invalid input.
#include <filesystem>

#include "packoracle/pack3d_voxel.hpp"
#include "packoracle/pack3d_voxel_json.hpp"
#include "packoracle/settle_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {


void add_pack3d_voxel_command(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string stones, output, report = "-", voxel, orientations = "z", occupancy = "closed", order = "volume",
                                 numbers = "decimal";
    std::vector<std::string> quaternions;
    std::size_t max_rounds = 100;
    bool no_settle = false;
    double time_limit = 0;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = pack3d_parent(app)->add_subcommand(
      "voxel", "Exact voxel deepest-bottom-left packer with void-fill relaxation (§2.2-2.4), settle, certify3d");
  sub->add_option("STONES", opts->stones, "scene JSON whose stones carry no pose (docs/certify3d.md)")->required();
  sub->add_option("--voxel", opts->voxel, "voxel side v (exact decimal or p/q, > 0)")->required();
  sub->add_option("--orientations", opts->orientations, "identity | z (4 quarter turns, default) | all (24 cube rotations)")
      ->check(CLI::IsMember({"identity", "z", "all"}));
  sub->add_option("--quaternion", opts->quaternions, "extra exact rotation w,x,y,z (repeatable)");
  sub->add_option("--occupancy", opts->occupancy, "closed (default: closed voxel meets closed stone) | open (open voxel meets it)")
      ->check(CLI::IsMember({"closed", "open"}));
  sub->add_option("--order", opts->order, "volume (decreasing exact volume, default) | input")->check(CLI::IsMember({"volume", "input"}));
  sub->add_option("--max-rounds", opts->max_rounds, "relaxation rounds before giving up (exit 4)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
  sub->add_flag("--no-settle", opts->no_settle, "skip the exact translation settle after the relaxation");
  sub->add_option("--time-limit", opts->time_limit, "seconds (0 = none): past it, undecided (exit 4) with the stones placed so far");
  sub->add_option("-o,--output", opts->output, "write the packed scene (exact poses) here");
  sub->add_option("--report", opts->report, "report file (- = stdout, default)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      const Scene scene = read_scene(opts->stones, model);
      VoxelPackOptions o;
      o.voxel = parse_exact(opts->voxel);
      o.turns = opts->orientations == "identity" ? AxisTurns::identity : opts->orientations == "all" ? AxisTurns::all : AxisTurns::z;
      for (const std::string& q : opts->quaternions) o.quaternions.push_back(parse_quaternion_option(q, model));
      o.occupancy = opts->occupancy == "open" ? VoxelOccupancy::open : VoxelOccupancy::closed;
      o.order = opts->order == "input" ? VoxelOrder::input : VoxelOrder::volume;
      o.max_rounds = opts->max_rounds;
      o.settle = !opts->no_settle;
      o.time_limit_seconds = opts->time_limit;
      const VoxelPackResult r = pack3d_voxel(scene, o);
      if (!opts->output.empty()) {
        const std::string dir = std::filesystem::path(opts->output).parent_path().string();
        write_text_file(opts->output, dump(scene_document(r.scene, dir)));
      }
      write_text_file(opts->report, dump(to_json(r)));
      if (r.time_limit_hit || !r.relaxation.fixpoint || (r.settle && !r.settle->fixpoint)) return ExitCode::undecided;
      return r.placed_count() == r.stones.size() ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace packoracle::cli
