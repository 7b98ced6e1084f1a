// packoracle/json_io.hpp — exact JSON input and canonical output (docs/formats.md).
// Number model: a JSON number literal is kept as its TEXT (nlohmann's SAX number-string callback)
// and parsed by parse_exact, so 0.1 is 1/10. Integers that fit 64 bits are kept as integers.
// Output rationals are "p/q" strings (integers "n"), with a double beside them where a key says so.
#pragma once
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

#include "packoracle/shape.hpp"
#include "packoracle/text_io.hpp"

namespace packoracle {

using Json = nlohmann::json;            // input DOM (float literals held as strings)
using OrderedJson = nlohmann::ordered_json;  // output documents keep their documented key order

// Parses JSON text; every non-integer number literal becomes a string holding its exact text.
// JSON's own number grammar applies first (`1.`, `.5`, `+1` are json_syntax), then parse_exact;
// a literal beyond the binary64 range (1e400) is number_too_large.
Json parse_json_exact(const std::string& text, const std::string& source_name);
// Reads a file ("-" = standard input) and parses it as above. Throws io_error / json_syntax.
Json read_json_file(const std::string& path);
// read_text_file, write_text_file, claim_output: packoracle/text_io.hpp (included above).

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
// The output convention of every writer: o[key] = "p/q", o[key + "_double"] = its nearest double.
void put_exact(OrderedJson& o, const std::string& key, const Rational& x);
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
