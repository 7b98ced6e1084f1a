// `packoracle validate SHAPE.json`: validates a shape document (§1.1) and prints it normalised
// (outer CCW, holes CW, exact "p/q" coordinates) with its exact area.
#include "packoracle/geometry2d_json.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

void add_validate_command(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string input, output = "-", numbers = "decimal";
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("validate", "Validate a shape document and print it normalised with its exact area");
  sub->add_option("SHAPE", opts->input, "shape JSON ({\"outer\": [...], \"holes\": [...]}), - for stdin")->required();
  sub->add_option("-o,--output", opts->output, "output file (- = stdout)");
  add_numbers_option(sub, opts->numbers);
  sub->callback([opts, &runner] {
    runner.action = [opts] {
      const NumberModel model = parse_number_model(opts->numbers);
      const Polygon p = read_shape(read_json_file(opts->input), model, std::nullopt, opts->input);
      write_text_file(opts->output, dump(validate_document(p, model)));
      return ExitCode::ok;
    };
  });
}

}  // namespace packoracle::cli
