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
#include "packoracle/resource_limits.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/error_document.hpp"

using namespace packoracle;

static void report(const Error& e) {
  write_text_file("-", cli::error_document_text(e));  // claims the output first (issue #14 item 9)
  std::cerr << cli::error_stderr_text(e);
}

// The one document of a run stopped by a limit: {"verdict": "undecided", "error": {resource_limit}}.
static std::string undecided_document(const std::string& message) {
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = "undecided";
  doc["error"] = cli::error_body(Error(ErrorCode::resource_limit, message));
  return dump(doc);
}

// Printed by the last-resort exit of src/core/resource_limits.cpp (built before the run, so
// printing it allocates nothing); the watchdog's claim makes it the run's only document.
static std::string g_memory_exit_document;
static void memory_limit_exit(const char* reason) {
  if (claim_output(OutputClaimant::watchdog)) {
    std::fwrite(g_memory_exit_document.data(), 1, g_memory_exit_document.size(), stdout);
    std::fflush(stdout);
  }
  std::fprintf(stderr, "packoracle: undecided: %s\n", reason);
  std::_Exit(static_cast<int>(ExitCode::undecided));
}

// A limit stopped the run (LimitExceeded, or an allocation refused past --memory-limit).
// The process ends here (_Exit): a run stopped mid-construction may leave blocks that unwinding could
// not free, and at-exit work (LeakSanitizer in the sanitized build, static destructors) must not
// turn the undecided answer into another exit code.
[[noreturn]] static void report_limit(const Error& e) {
  limits::set_memory_limit(0);  // what unwinding did not free must not stop the report itself
  write_text_file("-", undecided_document(e.message()));
  std::cerr << "packoracle: undecided: " << escape_for_display(e.message()) << "\n";
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(static_cast<int>(ExitCode::undecided));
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

// The whole command line, also entered by serve's request processes (cmd_serve.cpp).
int packoracle::cli::run_command_line(int argc, char** argv) {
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
  // Resource limits (issue #13, docs/robustness.md): the default is half the machine's memory.
  std::string memory_limit_text;
  const std::uint64_t default_memory = limits::default_memory_limit();
  app.add_option("--memory-limit", memory_limit_text,
                 "Give up past BYTES of counted memory (C++ and GMP allocations): print an undecided document and exit 4 "
                 "(never an OOM kill); suffix K/M/G/T (binary), none = no limit; default " + limits::format_bytes(default_memory) +
                 " (half of this machine's " + limits::format_bytes(limits::physical_memory()) + ")")
      ->check(CLI::Validator(
          [](std::string& s) {
            try {
              limits::parse_bytes(s);
              return std::string();
            } catch (const Error& e) {
              return "--memory-limit: " + e.message();
            }
          },
          "BYTES"));
  cli::Runner runner;
  cli::add_validate_command(app, runner);
  cli::add_geometry2d_commands(app, runner);
  cli::add_certify_command(app, runner);
  cli::add_geometry3d_commands(app, runner);
  cli::add_serve_command(app, runner);
  cli::add_merge_command(app, runner);
  cli::add_diff_command(app, runner);
  cli::add_nest_command(app, runner);
  cli::add_settle_commands(app, runner);
  cli::add_pack3d_heightmap_command(app, runner);
  cli::add_pack3d_voxel_command(app, runner);
  cli::add_diff3d_command(app, runner);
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
  const std::uint64_t memory_limit = memory_limit_text.empty() ? default_memory : limits::parse_bytes(memory_limit_text);
  if (memory_limit != 0) {
    g_memory_exit_document = undecided_document("memory limit of " + limits::format_bytes(memory_limit) + " reached");
    limits::set_limit_exit_handler(memory_limit_exit);
    limits::set_memory_limit(memory_limit);
  }
  const double time_limit = time_limit_text.empty() ? 0 : *parse_seconds(time_limit_text);
  if (time_limit > 0 && time_limit <= kMaxWatchedSeconds) {
    // Resource limit (design card): a watchdog answers "undecided" instead of letting a run hang.
    // The deadline is integer nanoseconds (<= 1e18, no overflow); the output claim makes "finished"
    // vs "timed out" one atomic decision, so exactly one document is printed (issue #14 item 9).
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::nanoseconds(static_cast<long long>(std::ceil(time_limit * 1e9)));
    static const std::string text = undecided_document("time limit of " + std::to_string(time_limit) + " s reached");
    std::thread([deadline] {
      std::this_thread::sleep_until(deadline);
      if (!claim_output(OutputClaimant::watchdog)) return;  // the run's document is out
      std::fwrite(text.data(), 1, text.size(), stdout);
      std::fflush(stdout);
      std::fputs("packoracle: undecided: time limit reached\n", stderr);
      std::_Exit(static_cast<int>(ExitCode::undecided));
    }).detach();
  }
  try {
    return static_cast<int>(runner.action ? runner.action() : ExitCode::usage);
  } catch (const limits::LimitExceeded& e) {
    report_limit(e);
  } catch (const Error& e) {
    report(e);
    return static_cast<int>(exit_code_for(e.code()));
  } catch (const std::bad_alloc& e) {
    report_limit(limits::to_error(e));
  } catch (const std::exception& e) {
    report(Error(ErrorCode::internal, e.what()));
    return static_cast<int>(ExitCode::internal);
  }
}

int main(int argc, char** argv) { return packoracle::cli::run_command_line(argc, argv); }
