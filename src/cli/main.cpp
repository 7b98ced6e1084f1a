// packoracle — command-line entry point. Exit codes (issue #2): 0 ok, 1 negative answer,
// 2 usage, 3 invalid input, 4 undecided, 70 internal.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "packoracle/json_io.hpp"
#include "src/cli/commands.hpp"

using namespace packoracle;

// Weak defaults so the tool links while a layer's commands are still being written.
__attribute__((weak)) void packoracle::cli::add_geometry2d_commands(CLI::App&, Runner&) {}
__attribute__((weak)) void packoracle::cli::add_certify_command(CLI::App&, Runner&) {}
__attribute__((weak)) void packoracle::cli::add_geometry3d_commands(CLI::App&, Runner&) {}

static void report(const Error& e) {
  OrderedJson err = OrderedJson::object();
  err["code"] = to_string(e.code());
  err["message"] = e.message();
  err["item"] = e.item() ? OrderedJson(*e.item()) : OrderedJson(nullptr);
  err["vertex"] = e.vertex() ? OrderedJson(*e.vertex()) : OrderedJson(nullptr);
  OrderedJson doc = OrderedJson::object();
  doc["error"] = std::move(err);
  std::cout << dump(doc);
  std::cerr << "packoracle: error: " << e.what() << "\n";
}

int main(int argc, char** argv) {
  CLI::App app{"packoracle: exact-arithmetic oracle for irregular 2D nesting and 3D stone packing"};
  app.set_version_flag("--version", std::string("packoracle ") + PACKORACLE_VERSION);
  app.require_subcommand(1);
  double time_limit = 0;
  app.add_option("--time-limit", time_limit,
                 "Give up after SECONDS of wall time: print an undecided document and exit 4 (never a hang)")
      ->check(CLI::NonNegativeNumber);
  cli::Runner runner;
  cli::add_validate_command(app, runner);
  cli::add_geometry2d_commands(app, runner);
  cli::add_certify_command(app, runner);
  cli::add_geometry3d_commands(app, runner);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : static_cast<int>(ExitCode::usage);
  }
  if (time_limit > 0) {
    // Resource limit (design card): a watchdog answers "undecided" instead of letting a run hang.
    std::thread([time_limit] {
      std::this_thread::sleep_for(std::chrono::duration<double>(time_limit));
      OrderedJson doc = OrderedJson::object();
      doc["verdict"] = "undecided";
      OrderedJson err = OrderedJson::object();
      err["code"] = to_string(ErrorCode::resource_limit);
      err["message"] = "time limit of " + std::to_string(time_limit) + " s reached";
      err["item"] = nullptr;
      err["vertex"] = nullptr;
      doc["error"] = std::move(err);
      const std::string text = dump(doc);
      std::fwrite(text.data(), 1, text.size(), stdout);
      std::fflush(stdout);
      std::fputs("packoracle: undecided: time limit reached\n", stderr);
      std::_Exit(static_cast<int>(ExitCode::undecided));
    }).detach();
  }
  try {
    return static_cast<int>(runner.action ? runner.action() : ExitCode::usage);
  } catch (const Error& e) {
    report(e);
    return static_cast<int>(exit_code_for(e.code()));
  } catch (const std::bad_alloc&) {
    report(Error(ErrorCode::resource_limit, "out of memory"));
    return static_cast<int>(ExitCode::undecided);
  } catch (const std::exception& e) {
    report(Error(ErrorCode::internal, e.what()));
    return static_cast<int>(ExitCode::internal);
  }
}
