// packoracle/text_io.hpp — reading and writing whole files (no JSON: mesh readers use it too).
// Number model: none (bytes). Split out of json_io.hpp (issue #9) so that a kernel reading a file
// does not depend on the JSON layer.
#pragma once
#include <string>

namespace packoracle {

// Throws invalid_argument for a path that is not valid UTF-8 (it could not be echoed), io_error.
std::string read_text_file(const std::string& path);
// "-" = stdout. Claims the output for the run first (claim_output); if the --time-limit watchdog
// already holds it, blocks (the watchdog prints "undecided" and ends the process).
void write_text_file(const std::string& path, const std::string& text);

// Exactly one result document per process (issue #14 item 9): the run and the --time-limit
// watchdog both claim before printing; the first claim wins, so the other prints nothing.
// Returns true if `who` holds the claim (now or already).
enum class OutputClaimant { run, watchdog };
bool claim_output(OutputClaimant who);

}  // namespace packoracle
