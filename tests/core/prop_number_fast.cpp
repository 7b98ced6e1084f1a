// The machine-integer fast paths of parse_exact and apply_number_model (issue #12 goal B,
// src/core/number_fast.hpp) against two independent oracles: the general GMP/MPFR paths
// (detail::parse_exact_general, detail::apply_number_model_general: digits·10^e assembled in GMP,
// rounding by mpfr_set_q + mpfr_subnormalize) and the C library's strtod / strtof on the same text.
// Generators: long digit strings around the 2^63 / 2^64 / 10^18 overflow points, leading and
// trailing zeros, signs, exponents (leading zeros, long, signed), binary64-printed values
// (%.17g: 0.30000000000000004), malformed text, and exact rounding ties of binary32 / binary64.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "packoracle/error.hpp"
#include "src/core/number_fast.hpp"

using namespace packoracle;

namespace {

bool canonical(const Rational& x) {
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  return sgn(x.get_den()) > 0 && g == 1;
}

// "value" or "error:<code>"
std::string outcome(Rational (*f)(std::string_view), const std::string& text, Rational* value = nullptr) {
  try {
    const Rational x = f(text);
    if (!canonical(x)) return "not canonical: " + to_string(x);
    if (value) *value = x;
    return to_string(x);
  } catch (const Error& e) {
    return std::string("error:") + to_string(e.code());
  }
}
Rational fast_entry(std::string_view t) { return parse_exact(t); }

std::string digits(int n, bool allow_all_nines = true) {
  std::string s;
  const int kind = *rc::gen::inRange(0, allow_all_nines ? 4 : 3);
  for (int i = 0; i < n; ++i) {
    if (kind == 0) s += static_cast<char>('0' + *rc::gen::inRange(0, 10));
    else if (kind == 1) s += i == 0 ? static_cast<char>('1' + *rc::gen::inRange(0, 9)) : '0';  // trailing zeros
    else if (kind == 2) s += static_cast<char>('0' + *rc::gen::inRange(0, 2));                  // zeros and ones
    else s += '9';
  }
  return s;
}

// Literal text from the grammar's corners, plus some malformed text.
std::string gen_literal() {
  const int pick = *rc::gen::inRange(0, 10);
  std::string sign = *rc::gen::element<std::string>("", "", "-", "+");
  if (pick == 0) {  // binary64-printed value
    const double d = *rc::gen::arbitrary<double>();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    return buf;
  }
  if (pick == 1) {  // around the machine-integer overflow points
    const std::string base = *rc::gen::element<std::string>("9223372036854775807", "9223372036854775808", "18446744073709551615",
                                                             "18446744073709551616", "999999999999999999", "1000000000000000000",
                                                             "100000000000000000", "1844674407370955161", "1844674407370955162");
    // half of them without a point (the integer-part accumulator), the rest with one anywhere
    const int dot = *rc::gen::arbitrary<bool>() ? static_cast<int>(base.size()) : *rc::gen::inRange(0, static_cast<int>(base.size()));
    std::string s = base;
    if (dot < static_cast<int>(base.size())) s.insert(dot == 0 ? 0 : dot, dot == 0 ? "0." : ".");
    return sign + s;
  }
  if (pick == 2) {  // malformed or odd
    return *rc::gen::element<std::string>("", ".", "-", "+", "1e", "1e+", "e5", "1.2.3", "--1", "+-1", "1e5.0", "0x10", "1 ", " 1", "inf",
                                          "nan", "1/0", "3/7", "-4/6", "1,5", "1e0000001", "0e99999999999", "1.e-3", ".5e1", "5.");
  }
  std::string ip = digits(*rc::gen::inRange(0, pick >= 7 ? 22 : 8));
  std::string fp = digits(*rc::gen::inRange(0, pick >= 7 ? 22 : 10));
  if (*rc::gen::inRange(0, 4) == 0) ip = std::string(static_cast<size_t>(*rc::gen::inRange(1, 25)), '0') + ip;  // leading zeros
  std::string s = sign + ip;
  if (!fp.empty() || *rc::gen::inRange(0, 3) == 0) s += "." + fp;
  if (*rc::gen::inRange(0, 3) == 0) {
    s += *rc::gen::element<std::string>("e", "E");
    s += *rc::gen::element<std::string>("", "+", "-");
    const int ed = *rc::gen::inRange(0, 4);
    s += ed == 0 ? std::string("000") + std::to_string(*rc::gen::inRange(0, 40))
                 : ed == 1 ? std::to_string(*rc::gen::inRange(0, 400)) : ed == 2 ? "123456789" : std::to_string(*rc::gen::inRange(0, 20));
  }
  return s;
}

// Independent rounding of a decimal literal by the C library (only for accepted decimal text).
Rational exact_of_double(double d) {
  Rational r(d);  // mpq_set_d is exact
  return r;
}

}  // namespace

TEST_CASE("number fast path: hand-written values", "[numbers]") {
  CHECK(parse_exact("0.1") == Rational(1, 10));
  CHECK(to_string(parse_exact("0.30000000000000004")) == "7500000000000001/25000000000000000");
  CHECK(to_string(parse_exact("-2.50")) == "-5/2");
  CHECK(to_string(parse_exact("+000123.4500e-2")) == "2469/2000");
  CHECK(to_string(parse_exact("9223372036854775807e-5")) == "9223372036854775807/100000");
  CHECK(to_string(parse_exact("18446744073709551615e-5")) == "3689348814741910323/20000");
  CHECK(to_string(parse_exact("0.0000000000000000001")) == "1/10000000000000000000");
  CHECK(to_string(parse_exact("0.00000000000000000001")) == "1/100000000000000000000");  // k = 20: general path
  CHECK(to_string(parse_exact("1e15")) == "1000000000000000");
  // 2^64 as digits: the 20th digit would wrap a 64-bit accumulator to 0
  CHECK(to_string(parse_exact("0.18446744073709551616")) == "17592186044416/95367431640625");
  CHECK_THROWS_AS(parse_exact("18446744073709551616"), Error);
  CHECK_THROWS_AS(parse_exact("1.0000000000000001e15"), Error);
  CHECK_THROWS_AS(parse_exact("1e16"), Error);
  CHECK(to_string(parse_exact("-0.000e7")) == "0");
  // binary32: 0.1 → 13421773 · 2^-27; a tie (1 + 2^-24) rounds to even (1), 1 + 3·2^-24 up to 1 + 2^-22
  CHECK(to_string(apply_number_model(parse_exact("0.1"), NumberModel::binary32)) == "13421773/134217728");
  CHECK(to_string(apply_number_model(Rational(16777217, 16777216), NumberModel::binary32)) == "1");
  CHECK(to_string(apply_number_model(Rational(16777219, 16777216), NumberModel::binary32)) == "4194305/4194304");
  CHECK(to_string(apply_number_model(parse_exact("0.1"), NumberModel::binary64)) == "3602879701896397/36028797018963968");
}

TEST_CASE("property: parse_exact fast path equals the general GMP parser", "[property]") {
  rc::prop("parse", [] {
    const std::string text = gen_literal();
    RC_TAG(text.size() > 19 ? "long" : "short");
    Rational fast, general;
    const std::string a = outcome(fast_entry, text, &fast), b = outcome(detail::parse_exact_general, text, &general);
    RC_ASSERT(a == b);
    if (a.rfind("error:", 0) == 0) return;
    for (NumberModel m : {NumberModel::binary32, NumberModel::binary64}) {
      const Rational r = apply_number_model(fast, m);
      RC_ASSERT(canonical(r));
      RC_ASSERT(r == detail::apply_number_model_general(fast, m));
    }
    // the C library's own rounding of the text (decimal literals only)
    if (text.find('/') == std::string::npos) {
      RC_ASSERT(apply_number_model(fast, NumberModel::binary64) == exact_of_double(std::strtod(text.c_str(), nullptr)));
      RC_ASSERT(apply_number_model(fast, NumberModel::binary32) == exact_of_double(std::strtof(text.c_str(), nullptr)));
    }
  });
}

TEST_CASE("property: binary32/binary64 fast rounding equals MPFR on one-limb fractions and ties", "[property]") {
  rc::prop("round", [] {
    const int prec = *rc::gen::element(24, 53);
    const int nb = *rc::gen::inRange(1, 65), db = *rc::gen::inRange(1, 65);
    auto bits = [](int b) {
      unsigned long long v = *rc::gen::arbitrary<unsigned long long>();
      v = b == 64 ? v : (v & ((1ull << b) - 1));
      return v | (1ull << (b - 1));
    };
    unsigned long long n = bits(nb), d = bits(db);
    if (*rc::gen::inRange(0, 3) == 0) {  // an exact tie: (2m + 1) / 2^j with m of prec bits
      n = ((bits(prec) << 1) | 1), d = 1ull << *rc::gen::inRange(0, 64);
    }
    Rational x;
    mpz_set_ui(mpq_numref(x.get_mpq_t()), n);
    mpz_set_ui(mpq_denref(x.get_mpq_t()), d);
    x.canonicalize();
    if (*rc::gen::arbitrary<bool>()) x = -x;
    const NumberModel m = prec == 24 ? NumberModel::binary32 : NumberModel::binary64;
    const Rational r = apply_number_model(x, m);
    RC_ASSERT(canonical(r));
    RC_ASSERT(r == detail::apply_number_model_general(x, m));
  });
}
