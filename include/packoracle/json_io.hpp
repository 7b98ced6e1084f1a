// packoracle/json_io.hpp — exact JSON input and canonical output (docs/formats.md).
// Number model: a JSON number literal is kept as its TEXT (nlohmann's SAX number-string callback)
// and parsed by parse_exact, so 0.1 is 1/10. Integers that fit 64 bits are kept as integers.
// Output rationals are "p/q" strings (integers "n"), with a double beside them where a key says so.
#pragma once
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

#include "packoracle/shape.hpp"

namespace packoracle {

using Json = nlohmann::json;            // input DOM (float literals held as strings)
using OrderedJson = nlohmann::ordered_json;  // output documents keep their documented key order

// Parses JSON text; every non-integer number literal becomes a string holding its exact text.
// JSON's own number grammar applies first (`1.`, `.5`, `+1` are json_syntax), then parse_exact;
// a literal beyond the binary64 range (1e400) is number_too_large.
Json parse_json_exact(const std::string& text, const std::string& source_name);
// Reads a file ("-" = standard input) and parses it as above. Throws io_error / json_syntax.
Json read_json_file(const std::string& path);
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

// Number: a JSON integer, a float literal, or a string "3/7" / "0.1"; then the number model.
Rational read_number(const Json& v, NumberModel model, const std::string& where);
Point2 read_point(const Json& v, NumberModel model, const std::string& where);
Ring read_ring(const Json& v, NumberModel model, const std::string& where);
// A shape document {"outer": [[x,y],...], "holes": [[[x,y],...],...]} (holes optional), validated.
Polygon read_shape(const Json& v, NumberModel model, std::optional<long> item, const std::string& where);
// Throws unknown_key for a key not in `allowed` (and wrong_type if v is not an object).
void check_keys(const Json& v, std::initializer_list<const char*> allowed, const std::string& where);
const Json& require(const Json& v, const char* key, const std::string& where);

OrderedJson to_json(const Rational& x);                     // "p/q"
OrderedJson to_json(const Point2& p);                       // ["x", "y"]
OrderedJson to_json(const Ring& r);
OrderedJson to_json(const Polygon& p);                      // {"outer": ..., "holes": ...}
// Canonical serialisation used by every command (2-space indent, trailing newline); an invalid
// UTF-8 byte in a string is written as U+FFFD, never an exception.
std::string dump(const OrderedJson& doc);

}  // namespace packoracle

#include "packoracle/region.hpp"
namespace packoracle {
// {"faces": [{"outer","holes"}...], "edges": [[[x,y],[x,y]]...], "points": [[x,y]...]}
OrderedJson to_json(const Region& r);
}  // namespace packoracle
