// CLI plumbing shared by the subcommand files (src/cli/cmd_*.cpp). Each file defines one
// add_*_command that registers a CLI11 subcommand and, when it is selected, stores the action to
// run after parsing. Actions return an ExitCode; packoracle::Error is turned into exit 3/4/70 by main.
#pragma once
#include <CLI/CLI.hpp>

#include <array>
#include <functional>
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/rational.hpp"

namespace packoracle::cli {

struct Runner {
  std::function<ExitCode()> action;
};

// --numbers decimal|binary64|binary32 (issue #2): shared by every command that reads numbers.
inline void add_numbers_option(CLI::App* sub, std::string& value) {
  sub->add_option("--numbers", value, "How input numbers are read: decimal (exact text, default), binary64, binary32")
      ->check(CLI::IsMember({"decimal", "binary64", "binary32"}))
      ->default_val("decimal");
}

// The whole command line (main.cpp): parses argv, runs the subcommand, returns the exit code.
int run_command_line(int argc, char** argv);

void add_validate_command(CLI::App& app, Runner& runner);
void add_geometry2d_commands(CLI::App& app, Runner& runner);  // nfp, ifp, feasible (cmd_geometry2d.cpp)
void add_certify_command(CLI::App& app, Runner& runner);      // certify (cmd_certify.cpp)
void add_geometry3d_commands(CLI::App& app, Runner& runner);  // mesh-check, proxy-check, heightmap-check, certify3d (cmd_mesh.cpp)
void add_certify3d_command(CLI::App& app, Runner& runner);    // certify3d (cmd_certify3d.cpp)
void add_serve_command(CLI::App& app, Runner& runner);        // serve (cmd_serve.cpp, issue #9)
void add_merge_command(CLI::App& app, Runner& runner);        // merge (cmd_merge.cpp, issue #9)
void add_diff_command(CLI::App& app, Runner& runner);         // diff nfp | ifp (cmd_diff.cpp, issue #8)
void add_nest_command(CLI::App& app, Runner& runner);         // nest (cmd_nest.cpp, issue #8)
void add_settle_commands(CLI::App& app, Runner& runner);      // settle, stability (cmd_settle.cpp)
void add_pack3d_voxel_command(CLI::App& app, Runner& runner); // pack3d voxel (cmd_pack3d_voxel.cpp, issue #11)
void add_diff3d_command(CLI::App& app, Runner& runner);       // diff3d (cmd_diff3d.cpp, issue #10)
// --quaternion w,x,y,z of the pack3d commands: four exact numbers (decimal or p/q) read under the
// --numbers model; anything else is invalid_argument.
inline std::array<Rational, 4> parse_quaternion_option(const std::string& text, NumberModel m) {
  std::array<Rational, 4> q;
  std::size_t pos = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t comma = text.find(',', pos);
    if ((k < 3) != (comma != std::string::npos))
      throw Error(ErrorCode::invalid_argument, "--quaternion takes w,x,y,z (four numbers), got '" + text + "'");
    q[k] = apply_number_model(parse_exact(text.substr(pos, k < 3 ? comma - pos : std::string::npos)), m);
    pos = comma + 1;
  }
  return q;
}
// pack3d heightmap | voxel (issue #11): each file registers its subcommand under the one "pack3d"
// parent, which the first caller creates.
inline CLI::App* pack3d_parent(CLI::App& app) {
  const auto found = app.get_subcommands([](CLI::App* s) { return s->get_name() == "pack3d"; });
  if (!found.empty()) return found.front();
  CLI::App* p = app.add_subcommand("pack3d", "3D reference packers: exact heightmap (§2.1) and voxel DBL (§2.2-2.4)");
  p->require_subcommand(1);
  return p;
}
void add_pack3d_heightmap_command(CLI::App& app, Runner& runner);  // pack3d heightmap (cmd_pack3d_heightmap.cpp)
// Each is defined exactly once in its cmd_*.cpp and linked normally (no weak stubs, issue #14):
// a missing file is a link error, never a binary without the subcommand.

}  // namespace packoracle::cli
