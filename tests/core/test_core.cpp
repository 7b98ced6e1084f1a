// core/: exact decimal parser, number models, canonical output, typed errors (issue #2).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using packoracle::test::Q;

static ErrorCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  FAIL("no error thrown");
  return ErrorCode::internal;
}

TEST_CASE("decimal parser is exact", "[core]") {
  CHECK(to_string(parse_exact("-12.5e-3")) == "-1/80");
  CHECK(to_string(parse_exact("0.1")) == "1/10");
  CHECK(to_string(parse_exact("1e-9")) == "1/1000000000");
  CHECK(to_string(parse_exact("1e9")) == "1000000000");
  CHECK(to_string(parse_exact("+.5")) == "1/2");
  CHECK(to_string(parse_exact("3/7")) == "3/7");
  CHECK(to_string(parse_exact("-6/14")) == "-3/7");
  CHECK(to_string(parse_exact("4900.0")) == "4900");
  CHECK(to_string(parse_exact("0.00000000000000000001")) == "1/100000000000000000000");
  CHECK(to_string(parse_exact("12345678901234567890e-20")) == "1234567890123456789/10000000000000000000");
  CHECK(to_string(parse_exact("-0")) == "0");
}

TEST_CASE("decimal parser rejects malformed numbers with bad_number", "[core]") {
  for (const char* s : {"", "nan", "NaN", "inf", "-inf", "1e", "1e+", ".", "0x10", "1/0", "1 ", " 1", "1..2",
                        "1/2/3", "--1", "1e5.5", "/3"}) {
    INFO(s);
    CHECK(code_of([&] { parse_exact(s); }) == ErrorCode::bad_number);
  }
}

TEST_CASE("huge numbers are rejected, not computed", "[core]") {
  CHECK(code_of([] { parse_exact("1e16"); }) == ErrorCode::number_too_large);
  CHECK(code_of([] { parse_exact("1e999999999"); }) == ErrorCode::number_too_large);
  CHECK(code_of([] { parse_exact("1e-5000"); }) == ErrorCode::number_too_large);
  CHECK(to_string(parse_exact("999999999999999")) == "999999999999999");
}

TEST_CASE("number models give the value the float held", "[core]") {
  const Rational tenth = parse_exact("0.1");
  CHECK(to_string(apply_number_model(tenth, NumberModel::decimal)) == "1/10");
  // 0.1 as binary64 = 3602879701896397 / 2^55
  CHECK(to_string(apply_number_model(tenth, NumberModel::binary64)) == "3602879701896397/36028797018963968");
  // 0.1 as binary32 = 13421773 / 2^27
  CHECK(to_string(apply_number_model(tenth, NumberModel::binary32)) == "13421773/134217728");
  // exactly representable values are unchanged
  CHECK(to_string(apply_number_model(Q("4900.5"), NumberModel::binary32)) == "9801/2");
  // 16777217 is not a float: ties to even gives 16777216
  CHECK(to_string(apply_number_model(Q("16777217"), NumberModel::binary32)) == "16777216");
  CHECK(parse_number_model("binary32") == NumberModel::binary32);
  CHECK(code_of([] { parse_number_model("f16"); }) == ErrorCode::invalid_argument);
}

TEST_CASE("JSON reader keeps number literals exact", "[core][json]") {
  const Json doc = parse_json_exact(R"({"a": 0.1, "b": 3, "c": -7, "d": "2/3", "e": 1e-9, "f": 123456789012345678901234})", "t");
  CHECK(to_string(read_number(doc["a"], NumberModel::decimal, "a")) == "1/10");
  CHECK(to_string(read_number(doc["b"], NumberModel::decimal, "b")) == "3");
  CHECK(to_string(read_number(doc["c"], NumberModel::decimal, "c")) == "-7");
  CHECK(to_string(read_number(doc["d"], NumberModel::decimal, "d")) == "2/3");
  CHECK(to_string(read_number(doc["e"], NumberModel::decimal, "e")) == "1/1000000000");
  CHECK(code_of([&] { read_number(doc["f"], NumberModel::decimal, "f"); }) == ErrorCode::number_too_large);
  CHECK(code_of([] { parse_json_exact("{\"a\": NaN}", "t"); }) == ErrorCode::json_syntax);
  CHECK(code_of([] { parse_json_exact("{\"a\": 1, \"a\": 2}", "t"); }) == ErrorCode::json_syntax);
  CHECK(code_of([&] { read_number(Json(true), NumberModel::decimal, "x"); }) == ErrorCode::wrong_type);
}

TEST_CASE("errors carry code, item and vertex", "[core]") {
  Error e(ErrorCode::self_intersection, "edges cross", 4, 7);
  CHECK(e.code() == ErrorCode::self_intersection);
  CHECK(*e.item() == 4);
  CHECK(*e.vertex() == 7);
  CHECK(std::string(e.what()) == "self_intersection (item 4, vertex 7): edges cross");
  CHECK(exit_code_for(ErrorCode::resource_limit) == ExitCode::undecided);
  CHECK(exit_code_for(ErrorCode::zero_area) == ExitCode::invalid_input);
}

TEST_CASE("floor_mod reduces angles exactly", "[core]") {
  CHECK(floor_mod(Q("-90"), 360) == 270);
  CHECK(floor_mod(Q("-180"), 360) == 180);
  CHECK(floor_mod(Q("720"), 360) == 0);
  CHECK(to_string(floor_mod(Q("-0.5"), 360)) == "719/2");
}

// Issue #14 item 6: input bytes that are not UTF-8 are escaped in every Error message, so the
// error document can always be written (nlohmann's dump throws on invalid UTF-8).
TEST_CASE("invalid UTF-8 is escaped as \\xNN; valid UTF-8 is kept", "[core]") {
  struct Row {
    std::string in, out;
  };
  const std::vector<Row> rows = {
      {"abc", "abc"},
      {"\xc3\xa9", "\xc3\xa9"},                          // é
      {"\xe2\x82\xac", "\xe2\x82\xac"},                  // €
      {"\xf0\x9d\x84\x9e", "\xf0\x9d\x84\x9e"},          // U+1D11E
      {"\xff", "\\xFF"},
      {"a\x80" "b", "a\\x80b"},                          // lone continuation byte
      {"\xc3", "\\xC3"},                                 // truncated 2-byte sequence
      {"\xe2\x82", "\\xE2\\x82"},                        // truncated 3-byte sequence
      {"\xc0\xaf", "\\xC0\\xAF"},                        // overlong '/'
      {"\xe0\x80\xaf", "\\xE0\\x80\\xAF"},               // overlong, 3 bytes
      {"\xed\xa0\x80", "\\xED\\xA0\\x80"},               // UTF-16 surrogate U+D800
      {"\xf4\x90\x80\x80", "\\xF4\\x90\\x80\\x80"},      // above U+10FFFF
      {"\xf5\x80\x80\x80", "\\xF5\\x80\\x80\\x80"},
  };
  for (const Row& r : rows) {
    INFO(r.out);
    CHECK(escape_invalid_utf8(r.in) == r.out);
    CHECK(is_valid_utf8(r.in) == (r.in == r.out));
  }
  const Error e(ErrorCode::bad_number, "'1\xff' is not a number");
  CHECK(e.message() == "'1\\xFF' is not a number");
  CHECK(std::string(e.what()) == "bad_number: '1\\xFF' is not a number");
  CHECK_NOTHROW(OrderedJson(e.message()).dump());
  CHECK(e.with_item(3).message() == e.message());
}
