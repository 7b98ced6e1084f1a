// `packoracle pack3d heightmap STONES.json --pitch h [options] -o SCENE.json` (issue #11 §2.1;
// docs/pack3d.md): the exact per-column interval heightmap packer; its packed scene is judged by
// certify3d. Exit 0: every stone placed, certified feasible; 1: some stone found no room, or
// (--sampled) certify3d finds the scene infeasible; 4: --time-limit reached (the scene so far is still
// written); 3: invalid input. An exact result that certify3d rejects would be a bug (internal error).
#include <filesystem>

#include "packoracle/certify3d.hpp"
#include "packoracle/pack3d_heightmap_json.hpp"
#include "packoracle/settle_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

struct Opts {
  std::string stones, output, report = "-", pitch, orientations = "identity", wh = "1", wc = "1/100";
  std::string order = "volume", numbers = "decimal";
  std::vector<std::string> quaternions;
  std::size_t max_candidates = 0;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  double time_limit = 0;
  bool sampled = false;
};

ExitCode run(const Opts& o) {
  const NumberModel m = parse_number_model(o.numbers);
  const Scene input = read_scene(o.stones, m);
  HeightmapPackOptions opt;
  opt.pitch = apply_number_model(parse_exact(o.pitch), m);
  opt.turns = o.orientations == "all" ? AxisTurns::all : o.orientations == "z" ? AxisTurns::z : AxisTurns::identity;
  for (const std::string& q : o.quaternions) opt.quaternions.push_back(parse_quaternion_option(q, m));
  opt.w_h = apply_number_model(parse_exact(o.wh), m);
  opt.w_c = apply_number_model(parse_exact(o.wc), m);
  opt.max_candidates = o.max_candidates;
  opt.seed = o.seed;
  opt.profile = o.sampled ? ProfileModel::sampled : ProfileModel::exact;
  opt.order = o.order == "input" ? PackOrder::input : PackOrder::volume;
  opt.time_limit = o.time_limit;
  const HeightmapPackResult r = pack3d_heightmap(input, opt);
  Certify3dOptions co;
  co.jobs = o.jobs;
  const Certify3dReport cert = certify3d(r.scene, co);
  if (!o.output.empty()) {
    const std::string dir = std::filesystem::path(o.output).parent_path().string();
    write_text_file(o.output, dump(scene_document(r.scene, dir)));
  }
  write_text_file(o.report, dump(to_json(r, input, opt, cert)));
  if (!cert.feasible && opt.profile == ProfileModel::exact)
    throw Error(ErrorCode::internal, "pack3d heightmap: certify3d rejects an exact-profile packing (a bug; report written)");
  if (!r.complete) return ExitCode::undecided;
  return r.unplaced.empty() && cert.feasible ? ExitCode::ok : ExitCode::negative;
}

}  // namespace

void add_pack3d_heightmap_command(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = pack3d_parent(app)->add_subcommand(
      "heightmap", "Exact per-column interval heightmap packer (§2.1): exact column profiles, certified by certify3d");
  sub->add_option("STONES", o->stones, "scene JSON with a box container and the stones (poses ignored), - for stdin")->required();
  sub->add_option("--pitch", o->pitch, "grid pitch h > 0 (exact decimal or p/q)")->required();
  sub->add_option("--orientations", o->orientations, "identity (default), z (4 quarter turns about z) or all (24 cube rotations)")
      ->check(CLI::IsMember({"identity", "z", "all"}));
  sub->add_option("--quaternion", o->quaternions, "extra exact rotation w,x,y,z (rational quaternion, R = M(q)/|q|^2); repeatable")
      ->take_all();
  sub->add_option("--wh", o->wh, "weight w_h of the raised height (exact, default 1)");
  sub->add_option("--wc", o->wc, "weight w_c of the corner term a_x + a_y (exact, default 1/100)");
  sub->add_option("--max-candidates", o->max_candidates, "feasible candidates scored per stone (0 = all, default)");
  sub->add_option("--seed", o->seed, "seed of the tie-break among equal scores (default 1; echoed)");
  sub->add_option("--order", o->order, "volume (largest first, default) or input")->check(CLI::IsMember({"volume", "input"}));
  sub->add_flag("--sampled", o->sampled, "use the seed's sampled profiles (vertices, centroids, cell centres) instead of exact ones");
  sub->add_option("--time-limit", o->time_limit, "seconds (0 = none): past it, undecided (exit 4) with the scene so far")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--jobs", o->jobs, "threads of the certify3d pass (output identical for every N)")->check(CLI::Range(1u, 256u));
  sub->add_option("-o,--output", o->output, "write the packed scene document (exact poses) here");
  sub->add_option("--report", o->report, "report file (- = stdout, default)");
  add_numbers_option(sub, o->numbers);
  sub->callback([o, &runner] { runner.action = [o] { return run(*o); }; });
}

}  // namespace packoracle::cli
