// core/: the number grammar as one rule and the binary models' rounding (issue #14: "Number
// grammar", item 5). Expected values are hand-written rationals; the subnormal cases are also
// checked against the C library's strtod / strtof on the same text (an independent rounding).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"

using namespace packoracle;

namespace {

std::string code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return to_string(e.code());
  }
  return "no error";
}

mpz_class pow_z(unsigned long base, unsigned long e) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), base, e);
  return r;
}
// m * 2^-k, exactly.
Rational dyadic(const mpz_class& m, unsigned long k) {
  Rational r(m, pow_z(2, k));
  r.canonicalize();
  return r;
}
// The exact decimal text of m * 2^-k (m >= 0): m*5^k with the point k digits from the right.
std::string decimal_text(const mpz_class& m, unsigned long k) {
  std::string d = mpz_class(m * pow_z(5, k)).get_str();
  if (d.size() <= k) d.insert(0, k + 1 - d.size(), '0');
  d.insert(d.size() - k, ".");
  return d;
}

}  // namespace

TEST_CASE("number grammar: accepted forms and their exact values", "[core][numbers]") {
  struct Row {
    const char* text;
    std::string value;  // hand-derived
  };
  const std::vector<Row> rows = {
      {"0", "0"}, {"-0", "0"}, {"+0", "0"}, {"-0.0e5", "0"}, {"+1", "1"}, {"-1", "-1"},
      {"1.", "1"}, {"-1.", "-1"}, {".5", "1/2"}, {"+.5", "1/2"}, {"-.25", "-1/4"}, {"1.e1", "10"},
      {"0001.2500", "5/4"}, {"1e+5", "100000"}, {"1E5", "100000"}, {"1e-5", "1/100000"},
      {"1e0000001", "10"}, {"1E-0003", "1/1000"}, {"2.5e+000", "5/2"}, {"-.5e1", "-5"},
      {"-12.5e-3", "-1/80"}, {"0.1", "1/10"}, {"4900.0", "4900"},
      // limits apply to the normalised value, not to the exponent's or the digits' size
      {"0.00001e20", "1000000000000000"}, {"1e15", "1000000000000000"}, {"-1e15", "-1000000000000000"},
      {"100000000000000000000e-5", "1000000000000000"}, {"0e999999999999999999999999", "0"},
      {"0.000e-99999999", "0"}, {"1e-1233", "1/1" + std::string(1233, '0')},
      // fractions
      {"3/7", "3/7"}, {"-6/14", "-3/7"}, {"+6/4", "3/2"}, {"007/014", "1/2"}, {"0/5", "0"}, {"-0/5", "0"},
  };
  for (const Row& r : rows) {
    INFO(r.text);
    CHECK(to_string(parse_exact(r.text)) == r.value);
  }
  // Long texts whose exponent cancels: 1 followed by 5000 zeros, times 10^-5000, is 1.
  CHECK(to_string(parse_exact("1" + std::string(5000, '0') + "e-5000")) == "1");
  CHECK(to_string(parse_exact("0." + std::string(5000, '0') + "3e5001")) == "3");
  CHECK(to_string(parse_exact(std::string(3000, '0') + "7")) == "7");
}

TEST_CASE("number grammar: malformed text is bad_number", "[core][numbers]") {
  for (const char* s : {"", "+", "-", ".", "+.", "e5", ".e5", "1e", "1e+", "1e-", "1.2.3", "1..2", "--1", "+-1",
                        "1e5.5", "1e5e5", "1,5", "1_000", "1 ", " 1", "1\t", "\n1", "1 /2", "1/ 2", "0x10", "0X1p3",
                        "1p3", "inf", "-inf", "Infinity", "nan", "NaN", "nan(1)", "1/0", "-1/0", "1/-2", "1.5/2",
                        "1e2/3", "2/4e1", "/3", "3/", "1/2/3", "\xd9\xa1", "1\xff"}) {
    INFO(s);
    CHECK(code_of([&] { parse_exact(s); }) == "bad_number");
  }
}

TEST_CASE("number grammar: limits are number_too_large", "[core][numbers]") {
  for (const char* s : {"1e16", "1000000000000001", "1.000000000000001e15", "-1000000000000000.5", "1e999999999",
                         "1e99999999999999999999", "1e-1234", "5e-1234", "1e-999999999999999999999",
                         "1000000000000001/1", "-2000000000000001/2"}) {
    INFO(s);
    CHECK(code_of([&] { parse_exact(s); }) == "number_too_large");
  }
  CHECK(to_string(parse_exact("2000000000000000/2")) == "1000000000000000");
  // bits: 1/2^4095 has a 4096-bit denominator (accepted), 1/2^4096 a 4097-bit one.
  CHECK(parse_exact("1/" + pow_z(2, 4095).get_str()) == dyadic(1, 4095));
  CHECK(code_of([] { parse_exact("1/" + pow_z(2, 4096).get_str()); }) == "number_too_large");
  // a fraction that reduces below the limits is fine
  CHECK(parse_exact(pow_z(2, 5000).get_str() + "/" + pow_z(2, 4999).get_str()) == 2);
}

TEST_CASE("JSON literals: JSON's grammar first, then the number grammar", "[core][numbers][json]") {
  for (const char* t : {"[1.]", "[.5]", "[+1]", "[01]", "[1e]", "[-]", "[0x10]", "[Infinity]", "[NaN]"}) {
    INFO(t);
    CHECK(code_of([&] { parse_json_exact(t, "t"); }) == "json_syntax");
  }
  // beyond binary64 (nlohmann's overflow error 406) is the number limit, not a syntax error
  for (const char* t : {"[1e400]", "[-1e400]", "[1" "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000]"}) {
    INFO(t);
    CHECK(code_of([&] { parse_json_exact(t, "t"); }) == "number_too_large");
  }
  const Json doc = parse_json_exact("[1e-400, 1E+0000001, -0, -0.0, 1e-5000, 12.5e-3]", "t");
  const auto read = [&](size_t i) { return read_number(doc[i], NumberModel::decimal, "x"); };
  CHECK(read(0) == Rational(mpz_class(1), pow_z(10, 400)));
  CHECK(to_string(read(1)) == "10");
  CHECK(to_string(read(2)) == "0");
  CHECK(to_string(read(3)) == "0");
  CHECK(code_of([&] { read(4); }) == "number_too_large");
  CHECK(to_string(read(5)) == "1/80");
  // a JSON string holds the number grammar's text: "1." and ".5" are fine there
  CHECK(to_string(read_number(Json("1."), NumberModel::decimal, "x")) == "1");
  CHECK(to_string(read_number(Json(".5"), NumberModel::decimal, "x")) == "1/2");
}

// Item 5: subnormals are rounded once, straight onto the format's grid. Each case is m * 2^-k,
// written as its exact decimal text, with the hand-derived result M * 2^-K.
namespace {
struct Sub {
  const char* what;
  mpz_class m;
  unsigned long k;
  mpz_class rm;  // expected M (sign included); K below
  unsigned long rk;
};
const mpz_class one = 1;
}  // namespace

TEST_CASE("binary64 subnormals: rounded once, equal to strtod", "[core][numbers]") {
  const mpz_class u = pow_z(2, 60);  // cases are scaled by 2^60: m * 2^-(k+60) with m = a*2^60 +- 1
  const std::vector<Sub> cases = {
      {"smallest subnormal 2^-1074", 1 * u, 1074 + 60, 1, 1074},
      {"half the smallest (tie -> 0)", 1 * u, 1075 + 60, 0, 1074},
      {"just above that half -> 2^-1074", 1 * u + 1, 1075 + 60, 1, 1074},
      {"just below that half -> 0", 1 * u - 1, 1075 + 60, 0, 1074},
      {"1.5 units (tie -> 2)", 3 * u, 1075 + 60, 2, 1074},
      {"2.5 units (tie -> 2)", 5 * u, 1075 + 60, 2, 1074},
      {"just above 2.5 units -> 3", 5 * u + 1, 1075 + 60, 3, 1074},
      {"just below 1.5 units -> 1", 3 * u - 1, 1075 + 60, 1, 1074},
      {"largest subnormal", (pow_z(2, 52) - 1) * u, 1074 + 60, pow_z(2, 52) - 1, 1074},
      {"halfway largest subnormal / 2^-1022 (tie -> even 2^-1022)", (pow_z(2, 53) - 1) * u, 1075 + 60, pow_z(2, 52), 1074},
      {"just below that halfway -> largest subnormal", (pow_z(2, 53) - 1) * u - 1, 1075 + 60, pow_z(2, 52) - 1, 1074},
      {"just below 2^-1022 -> 2^-1022", pow_z(2, 52) * u - 1, 1074 + 60, pow_z(2, 52), 1074},
      {"smallest normal 2^-1022", one, 1022, pow_z(2, 52), 1074},
      {"2^-1100 -> 0", one, 1100, 0, 1074},
  };
  for (const Sub& c : cases) {
    for (int sign : {1, -1}) {
      const std::string text = (sign < 0 ? "-" : "") + decimal_text(c.m, c.k);
      INFO(c.what << (sign < 0 ? " (negative)" : ""));
      const Rational got = apply_number_model(parse_exact(text), NumberModel::binary64);
      CHECK(got == sign * dyadic(c.rm, c.rk));
      CHECK(got == Rational(std::strtod(text.c_str(), nullptr)));
    }
  }
  // decimal texts near the boundaries (not dyadic): strtod is the oracle
  for (const char* t : {"4.9406564584124654e-324", "2.4703282292062327e-324", "2.4703282292062328e-324",
                        "7.4109846876186982e-324", "2.2250738585072009e-308", "2.2250738585072011e-308",
                        "2.2250738585072014e-308", "1e-320", "-3e-310"}) {
    INFO(t);
    CHECK(apply_number_model(parse_exact(t), NumberModel::binary64) == Rational(std::strtod(t, nullptr)));
  }
}

TEST_CASE("binary32 subnormals: rounded once, equal to strtof", "[core][numbers]") {
  const mpz_class u = pow_z(2, 50);
  const std::vector<Sub> cases = {
      {"smallest subnormal 2^-149", 1 * u, 149 + 50, 1, 149},
      {"half the smallest (tie -> 0)", 1 * u, 150 + 50, 0, 149},
      {"just above that half -> 2^-149", 1 * u + 1, 150 + 50, 1, 149},
      {"just below that half -> 0", 1 * u - 1, 150 + 50, 0, 149},
      {"2.5 units (tie -> 2)", 5 * u, 150 + 50, 2, 149},
      {"just above 2.5 units -> 3", 5 * u + 1, 150 + 50, 3, 149},
      {"largest subnormal", (pow_z(2, 23) - 1) * u, 149 + 50, pow_z(2, 23) - 1, 149},
      {"halfway largest subnormal / 2^-126 (tie -> 2^-126)", (pow_z(2, 24) - 1) * u, 150 + 50, pow_z(2, 23), 149},
      {"just below that halfway -> largest subnormal", (pow_z(2, 24) - 1) * u - 1, 150 + 50, pow_z(2, 23) - 1, 149},
      {"just below 2^-126 -> 2^-126", pow_z(2, 23) * u - 1, 149 + 50, pow_z(2, 23), 149},
      {"smallest normal 2^-126", one, 126, pow_z(2, 23), 149},
      {"2^-160 -> 0", one, 160, 0, 149},
  };
  for (const Sub& c : cases) {
    for (int sign : {1, -1}) {
      const std::string text = (sign < 0 ? "-" : "") + decimal_text(c.m, c.k);
      INFO(c.what << (sign < 0 ? " (negative)" : ""));
      const Rational got = apply_number_model(parse_exact(text), NumberModel::binary32);
      CHECK(got == sign * dyadic(c.rm, c.rk));
      CHECK(got == Rational(static_cast<double>(std::strtof(text.c_str(), nullptr))));
    }
  }
  for (const char* t : {"1.4012985e-45", "7.006492e-46", "7.0064924e-46", "1.1754942e-38", "1.1754943e-38",
                        "1.17549435e-38", "3e-40", "-1e-41"}) {
    INFO(t);
    CHECK(apply_number_model(parse_exact(t), NumberModel::binary32) ==
          Rational(static_cast<double>(std::strtof(t, nullptr))));
  }
}
