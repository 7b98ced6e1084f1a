// Exact decimal parser and number models (issue #2, "core/"). GMP parses integers and p/q
// but not decimals, so the decimal form is assembled here as digits · 10^e exactly.
#include "packoracle/rational.hpp"

#include <mpfr.h>

#include <cctype>
#include <cmath>

#include "packoracle/error.hpp"

namespace packoracle {

NumberModel parse_number_model(std::string_view name) {
  if (name == "decimal") return NumberModel::decimal;
  if (name == "binary64") return NumberModel::binary64;
  if (name == "binary32") return NumberModel::binary32;
  throw Error(ErrorCode::invalid_argument,
              "unknown number model '" + std::string(name) + "' (decimal, binary64, binary32)");
}

const char* to_string(NumberModel model) {
  switch (model) {
    case NumberModel::decimal: return "decimal";
    case NumberModel::binary64: return "binary64";
    case NumberModel::binary32: return "binary32";
  }
  return "decimal";
}

static Error bad(std::string_view text, const char* why) {
  return Error(ErrorCode::bad_number, "'" + std::string(text) + "' is not a number: " + why);
}

static bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

void check_number_limits(const Rational& x, std::string_view text) {
  if (mpz_sizeinbase(x.get_num_mpz_t(), 2) > kMaxNumberBits ||
      mpz_sizeinbase(x.get_den_mpz_t(), 2) > kMaxNumberBits)
    throw Error(ErrorCode::number_too_large,
                "'" + std::string(text) + "' needs more than " + std::to_string(kMaxNumberBits) + " bits");
  static const Rational limit("1000000000000000");
  if (abs(x) > limit)
    throw Error(ErrorCode::number_too_large,
                "'" + std::string(text) + "' exceeds the coordinate limit 10^15 in magnitude");
}

Rational parse_exact(std::string_view text) {
  std::string_view s = text;
  if (s.empty()) throw bad(text, "empty");
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  Rational result;
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view p = s.substr(0, slash), q = s.substr(slash + 1);
    if (!all_digits(p) || !all_digits(q)) throw bad(text, "a fraction is digits/digits");
    if (p.size() > kMaxNumberBits || q.size() > kMaxNumberBits)
      throw Error(ErrorCode::number_too_large, "'" + std::string(text) + "' has too many digits");
    mpz_class num(std::string(p), 10), den(std::string(q), 10);
    if (den == 0) throw bad(text, "zero denominator");
    result = Rational(num, den);
    result.canonicalize();
  } else {
    // mantissa: digits [. digits] | . digits ; exponent: [eE] [+-] digits
    size_t epos = s.find_first_of("eE");
    std::string_view mant = s.substr(0, epos);
    long exponent = 0;
    if (epos != std::string_view::npos) {
      std::string_view e = s.substr(epos + 1);
      bool eneg = false;
      if (!e.empty() && (e[0] == '+' || e[0] == '-')) {
        eneg = e[0] == '-';
        e.remove_prefix(1);
      }
      if (!all_digits(e)) throw bad(text, "malformed exponent");
      if (e.size() > 6) throw Error(ErrorCode::number_too_large, "'" + std::string(text) + "' has a huge exponent");
      exponent = std::stol(std::string(e));
      if (eneg) exponent = -exponent;
    }
    size_t dot = mant.find('.');
    std::string_view ip = mant.substr(0, dot);
    std::string_view fp = dot == std::string_view::npos ? std::string_view() : mant.substr(dot + 1);
    if (ip.empty() && fp.empty()) throw bad(text, "no digits");
    if ((!ip.empty() && !all_digits(ip)) || (!fp.empty() && !all_digits(fp)) ||
        (dot != std::string_view::npos && fp.empty() && ip.empty()))
      throw bad(text, "only digits, one '.', and an exponent are allowed");
    if (dot != std::string_view::npos && fp.empty()) throw bad(text, "a '.' must be followed by digits");
    exponent -= static_cast<long>(fp.size());
    if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent ||
        ip.size() + fp.size() > kMaxNumberBits)
      throw Error(ErrorCode::number_too_large, "'" + std::string(text) + "' is outside the accepted range");
    std::string digits = std::string(ip) + std::string(fp);
    mpz_class m(digits.empty() ? std::string("0") : digits, 10);
    mpz_class p10;
    mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
    if (exponent >= 0) result = Rational(m * p10);
    else result = Rational(m, p10);
    result.canonicalize();
  }
  if (negative) result = -result;
  check_number_limits(result, text);
  return result;
}

Rational apply_number_model(const Rational& x, NumberModel model) {
  if (model == NumberModel::decimal) return x;
  const mpfr_prec_t prec = model == NumberModel::binary64 ? 53 : 24;
  mpfr_t f;
  mpfr_init2(f, prec);
  // Round x to `prec` bits, nearest-even: for binary64 that is the double nearest to x; for
  // binary32 it is the float nearest to x as long as x is in the normal float range.
  mpfr_set_q(f, x.get_mpq_t(), MPFR_RNDN);
  Rational out;
  if (model == NumberModel::binary32) {
    float v = mpfr_get_flt(f, MPFR_RNDN);  // exact unless subnormal (then rounds once more)
    if (!std::isfinite(v)) {
      mpfr_clear(f);
      throw Error(ErrorCode::number_too_large, to_string(x) + " overflows binary32");
    }
    if (v != 0 && std::fabs(v) < 1.17549435e-38f) {
      // below the normal range: round x directly to the subnormal grid, exactly once
      mpfr_set_prec(f, 200);
      mpfr_set_q(f, x.get_mpq_t(), MPFR_RNDN);
      v = mpfr_get_flt(f, MPFR_RNDN);
    }
    out = Rational(static_cast<double>(v));
  } else {
    double v = mpfr_get_d(f, MPFR_RNDN);
    if (!std::isfinite(v)) {
      mpfr_clear(f);
      throw Error(ErrorCode::number_too_large, to_string(x) + " overflows binary64");
    }
    out = Rational(v);
  }
  mpfr_clear(f);
  return out;
}

Rational floor_mod(const Rational& x, const Rational& m) {
  const Rational q = x / m;
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  Rational r = x - Rational(f) * m;
  r.canonicalize();
  return r;
}

std::string to_string(const Rational& x) {
  if (x.get_den() == 1) return x.get_num().get_str();
  return x.get_num().get_str() + "/" + x.get_den().get_str();
}

double to_double(const Rational& x) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, x.get_mpq_t(), MPFR_RNDN);
  double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

}  // namespace packoracle
