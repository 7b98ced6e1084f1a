// 3D mesh commands (issue #4, part A): mesh-check, proxy-check, heightmap-check; registers
// certify3d (part B, cmd_certify3d.cpp) through add_certify3d_command.
#include <iostream>

#include "packoracle/heightmap_json.hpp"
#include "packoracle/mesh_check_json.hpp"
#include "packoracle/proxy_json.hpp"
#include "packoracle/scene3d_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

void emit(const std::string& output, const std::string& format, const OrderedJson& doc) {
  write_text_file(output, format == "text" ? key_value_text(doc) : dump(doc));
}

void add_format_option(CLI::App* sub, std::string& value) {
  sub->add_option("--format", value, "Output format: json (default) or text")
      ->check(CLI::IsMember({"json", "text"}))
      ->default_val("json");
}

void add_mesh_check(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string input, output = "-", numbers = "decimal", format = "json";
    bool require_simple = false;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "mesh-check", "Check that a mesh is a valid closed solid; exact volume, centre of mass and bbox");
  sub->add_option("FILE", opts->input, "mesh file (.obj, .ply, .off, .stl)")->required();
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_format_option(sub, opts->format);
  add_numbers_option(sub, opts->numbers);
  sub->add_flag("--require-simple", opts->require_simple,
                "also require genus 0, one component and no unused vertices");
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      const Mesh m = read_mesh(opts->input, model);
      MeshCheckOptions o;
      o.require_simple = opts->require_simple;
      const MeshReport r = check_mesh(m, o);
      emit(opts->output, opts->format, mesh_check_document(r, opts->input, model, opts->require_simple));
      if (!r.valid) {
        std::cerr << "packoracle: error: " << escape_for_display(r.error->what()) << "\n";
        return ExitCode::invalid_input;
      }
      return ExitCode::ok;
    };
  });
}

void add_proxy_check(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string input, output = "-", numbers = "decimal", format = "json";
    std::vector<std::string> pieces;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "proxy-check", "Exact missed / false collision volumes of a convex-decomposition proxy of a mesh");
  sub->add_option("MESH", opts->input, "the stone mesh")->required();
  sub->add_option("--pieces", opts->pieces, "the proxy pieces (meshes)")->required()->expected(1, -1);
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_format_option(sub, opts->format);
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      const Mesh m = read_mesh(opts->input, model);
      std::vector<Mesh> pieces;
      for (const auto& p : opts->pieces) pieces.push_back(read_mesh(p, model));
      const ProxyReport r = proxy_check(m, pieces);
      emit(opts->output, opts->format, proxy_check_document(r, opts->input, opts->pieces, model));
      return r.verdict == ProxyVerdict::unsafe ? ExitCode::negative : ExitCode::ok;
    };
  });
}

void add_heightmap_check(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string input, output = "-", numbers = "decimal", format = "json", pitch, pose, svg;
    bool all_cells = false;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "heightmap-check", "Exact column profile B(m), T(m) of a solid vs. the sampled heightmap (§2.1)");
  sub->add_option("MESH", opts->input, "the stone mesh")->required();
  sub->add_option("--pitch", opts->pitch, "grid pitch h (exact: 0.5, 1/3)")->required();
  sub->add_option("--pose", opts->pose,
                  "pose JSON as in the scene format: {\"quaternion\": [w,x,y,z] | \"matrix\": [[...]x3], "
                  "\"translation\": [x,y,z]}");
  sub->add_option("--svg", opts->svg, "write a deficit map (SVG) to this file");
  sub->add_flag("--all-cells", opts->all_cells, "list every cell, not only the non-conservative ones");
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_format_option(sub, opts->format);
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      Mesh m = read_mesh(opts->input, model);
      Rational h;
      try {
        h = parse_exact(opts->pitch);
      } catch (const Error& e) {
        throw Error(ErrorCode::invalid_argument, "--pitch: " + e.message());
      }
      if (sgn(h) <= 0) throw Error(ErrorCode::invalid_argument, "--pitch must be > 0");
      std::optional<Pose> pose;
      require_valid_solid(m, 0);
      if (!opts->pose.empty()) {
        // --pose: the scene format's pose, read by the one pose reader (issue #14).
        pose = read_pose(parse_json_exact(opts->pose, "--pose"), model, "--pose");
        m = posed(m, *pose);
      }
      const HeightmapReport r = heightmap_check(m, h);
      if (!opts->svg.empty()) write_text_file(opts->svg, heightmap_svg(r));
      emit(opts->output, opts->format, heightmap_check_document(r, opts->input, model, pose, opts->all_cells));
      return r.conservative ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace

void add_geometry3d_commands(CLI::App& app, Runner& runner) {
  add_mesh_check(app, runner);
  add_proxy_check(app, runner);
  add_heightmap_check(app, runner);
  add_certify3d_command(app, runner);
}

}  // namespace packoracle::cli
