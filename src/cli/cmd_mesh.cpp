// 3D mesh commands (issue #4, part A): mesh-check, proxy-check, heightmap-check; registers
// certify3d (part B, cmd_certify3d.cpp) through add_certify3d_command.
#include <iostream>

#include "packoracle/heightmap_check.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/mesh.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/proxy_check.hpp"
#include "packoracle/scene3d.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

// --format text: one "key: value" line per top-level member (values as compact JSON).
std::string as_text(const OrderedJson& doc) {
  std::string out;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    out += it.key() + ": ";
    out += it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
    out += "\n";
  }
  return out;
}

void emit(const std::string& output, const std::string& format, const OrderedJson& doc) {
  write_text_file(output, format == "text" ? as_text(doc) : dump(doc));
}

void add_format_option(CLI::App* sub, std::string& value) {
  sub->add_option("--format", value, "Output format: json (default) or text")
      ->check(CLI::IsMember({"json", "text"}))
      ->default_val("json");
}

// --pose: the scene format's pose, read by the one pose reader (scene3d.hpp read_pose; issue #14).
struct PoseArg {
  Pose pose;
  OrderedJson doc;
};

PoseArg read_pose_arg(const std::string& text, NumberModel model) {
  PoseArg p;
  p.pose = read_pose(parse_json_exact(text, "--pose"), model, "--pose");
  OrderedJson rows = OrderedJson::array();
  for (const auto& row : p.pose.rotation)
    rows.push_back(OrderedJson::array({to_json(row[0]), to_json(row[1]), to_json(row[2])}));
  p.doc = OrderedJson::object();
  p.doc["matrix"] = rows;
  p.doc["translation"] = to_json(p.pose.translation);
  p.doc["rigid"] = p.pose.rigid ? "rigid" : "not_rigid";
  return p;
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
      OrderedJson doc = to_json(r);
      OrderedJson full = OrderedJson::object();
      full["file"] = opts->input;
      full["numbers"] = to_string(model);
      full["require_simple"] = opts->require_simple;
      for (auto it = doc.begin(); it != doc.end(); ++it) full[it.key()] = it.value();
      emit(opts->output, opts->format, full);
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
      OrderedJson doc = OrderedJson::object();
      const bool unsafe = sgn(r.missed_volume) > 0 || !r.all_convex;
      doc["verdict"] = unsafe ? "unsafe" : sgn(r.false_volume) > 0 ? "conservative" : "exact";
      doc["file"] = opts->input;
      doc["numbers"] = to_string(model);
      OrderedJson body = to_json(r);
      for (std::size_t i = 0; i < opts->pieces.size(); ++i) body["pieces"][i]["file"] = opts->pieces[i];
      for (auto it = body.begin(); it != body.end(); ++it) doc[it.key()] = it.value();
      emit(opts->output, opts->format, doc);
      return unsafe ? ExitCode::negative : ExitCode::ok;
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
      OrderedJson pose = nullptr;
      require_valid_solid(m, 0);
      if (!opts->pose.empty()) {
        const PoseArg p = read_pose_arg(opts->pose, model);
        m = posed(m, p.pose);
        pose = p.doc;
      }
      const HeightmapReport r = heightmap_check(m, h);
      OrderedJson doc = OrderedJson::object();
      doc["verdict"] = r.non_conservative == 0 ? "conservative" : "not_conservative";
      doc["file"] = opts->input;
      doc["numbers"] = to_string(model);
      doc["pose"] = pose;
      OrderedJson body = to_json(r, opts->all_cells);
      for (auto it = body.begin(); it != body.end(); ++it) doc[it.key()] = it.value();
      if (!opts->svg.empty()) write_text_file(opts->svg, heightmap_svg(r));
      emit(opts->output, opts->format, doc);
      return r.non_conservative == 0 ? ExitCode::ok : ExitCode::negative;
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
