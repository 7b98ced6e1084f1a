// packoracle — command-line entry point. Exit codes (issue #2): 0 ok, 1 negative answer,
// 2 usage, 3 invalid input, 4 undecided, 70 internal.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "packoracle/json_io.hpp"
#include "src/cli/commands.hpp"

using namespace packoracle;

static void report(const Error& e) {
  OrderedJson err = OrderedJson::object();
  err["code"] = to_string(e.code());
  err["message"] = e.message();
  err["item"] = e.item() ? OrderedJson(*e.item()) : OrderedJson(nullptr);
  err["vertex"] = e.vertex() ? OrderedJson(*e.vertex()) : OrderedJson(nullptr);
  OrderedJson doc = OrderedJson::object();
  doc["error"] = std::move(err);
  write_text_file("-", dump(doc));  // claims the output first (issue #14 item 9)
  std::cerr << "packoracle: error: " << escape_for_display(e.what()) << "\n";
}

// --time-limit above this is no limit (31 years; also keeps the nanosecond deadline in range).
constexpr double kMaxWatchedSeconds = 1e9;

// SECONDS: a decimal number >= 0 or "inf"; NaN, negative, hex, empty and trailing text are refused.
static std::optional<double> parse_seconds(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])) || s.find_first_of("xX") != std::string::npos)
    return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || std::isnan(v) || v < 0) return std::nullopt;
  return v;
}

int main(int argc, char** argv) {
  CLI::App app{"packoracle: exact-arithmetic oracle for irregular 2D nesting and 3D stone packing"};
  app.set_version_flag("--version", std::string("packoracle ") + PACKORACLE_VERSION);
  app.require_subcommand(1);
  std::string time_limit_text;
  app.add_option("--time-limit", time_limit_text,
                 "Give up after SECONDS of wall time: print an undecided document and exit 4 (never a hang); "
                 "above 1e9 (or inf) = no limit")
      ->check(CLI::Validator(
          [](std::string& s) { return parse_seconds(s) ? std::string() : "--time-limit needs a number >= 0 (or inf), not '" + s + "'"; },
          "SECONDS"));
  cli::Runner runner;
  cli::add_validate_command(app, runner);
  cli::add_geometry2d_commands(app, runner);
  cli::add_certify_command(app, runner);
  cli::add_geometry3d_commands(app, runner);
  cli::add_settle_commands(app, runner);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 echoes the offending argument: shown escaped, like every other message (issue #14 item 6).
    std::ostringstream out, err;
    const int rc = app.exit(e, out, err);
    std::cout << escape_for_display(out.str());
    std::cerr << escape_for_display(err.str());
    return rc == 0 ? 0 : static_cast<int>(ExitCode::usage);
  }
  const double time_limit = time_limit_text.empty() ? 0 : *parse_seconds(time_limit_text);
  if (time_limit > 0 && time_limit <= kMaxWatchedSeconds) {
    // Resource limit (design card): a watchdog answers "undecided" instead of letting a run hang.
    // The deadline is integer nanoseconds (<= 1e18, no overflow); the output claim makes "finished"
    // vs "timed out" one atomic decision, so exactly one document is printed (issue #14 item 9).
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::nanoseconds(static_cast<long long>(std::ceil(time_limit * 1e9)));
    std::thread([deadline, time_limit] {
      std::this_thread::sleep_until(deadline);
      if (!claim_output(OutputClaimant::watchdog)) return;  // the run's document is out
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
