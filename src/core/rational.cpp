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
static Error too_large(std::string_view text, const std::string& why) {
  return Error(ErrorCode::number_too_large, "'" + std::string(text) + "' " + why);
}

static bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}
static std::string_view strip_leading_zeros(std::string_view s) {
  while (!s.empty() && s[0] == '0') s.remove_prefix(1);
  return s;
}

void check_number_limits(const Rational& x, std::string_view text) {
  if (mpz_sizeinbase(x.get_num_mpz_t(), 2) > kMaxNumberBits ||
      mpz_sizeinbase(x.get_den_mpz_t(), 2) > kMaxNumberBits)
    throw too_large(text, "needs more than " + std::to_string(kMaxNumberBits) + " bits");
  static const Rational limit("1000000000000000");
  if (abs(x) > limit) throw too_large(text, "exceeds the coordinate limit 10^15 in magnitude");
}

// The number grammar (docs/formats.md "Numbers", issue #14):
//   number   = [sign] ( decimal | digits "/" digits )
//   decimal  = ( digits [ "." [digits] ] | "." digits ) [ ("e"|"E") [sign] digits ]
// The limits apply to the exact reduced value only (|x| <= 10^15, numerator and denominator
// <= kMaxNumberBits bits), so "1e0000001" is 10 and "0.00001e20" is 10^15. Before any big power
// is computed, a value that cannot meet them is rejected from its digit counts (bounded work).
static Rational parse_decimal(std::string_view text, std::string_view s) {
  const size_t epos = s.find_first_of("eE");
  const std::string_view mant = s.substr(0, epos);
  const size_t dot = mant.find('.');
  const std::string_view ip = mant.substr(0, dot);
  const std::string_view fp = dot == std::string_view::npos ? std::string_view() : mant.substr(dot + 1);
  if ((!ip.empty() && !all_digits(ip)) || (!fp.empty() && !all_digits(fp)))
    throw bad(text, "only digits, one '.', and an exponent are allowed");
  if (ip.empty() && fp.empty()) throw bad(text, "no digits");
  // Exponent, kept as text until it is known to be small.
  bool eneg = false;
  std::string_view edigits;
  if (epos != std::string_view::npos) {
    std::string_view e = s.substr(epos + 1);
    if (!e.empty() && (e[0] == '+' || e[0] == '-')) {
      eneg = e[0] == '-';
      e.remove_prefix(1);
    }
    if (!all_digits(e)) throw bad(text, "malformed exponent");
    edigits = strip_leading_zeros(e);
  }
  // Significant digits m (no leading or trailing zeros): value = m * 10^(exp10).
  std::string digits = std::string(ip) + std::string(fp);
  std::string_view m = strip_leading_zeros(digits);
  size_t trailing = 0;
  while (trailing < m.size() && m[m.size() - 1 - trailing] == '0') ++trailing;
  m = m.substr(0, m.size() - trailing);
  if (m.empty()) return Rational(0);  // 0, 0.000, 0e99999999999: exactly zero
  if (edigits.size() > 18) throw too_large(text, "is outside the accepted range (exponent)");
  long long e10 = edigits.empty() ? 0 : std::stoll(std::string(edigits));
  if (eneg) e10 = -e10;
  e10 += static_cast<long long>(trailing) - static_cast<long long>(fp.size());
  // |value| >= 10^(e10 + |m| - 1); a reduced denominator keeps 2^-e10 or 5^-e10 whole
  // (m has no factor 10), so it needs at least -e10 bits.
  const long long magnitude = e10 + static_cast<long long>(m.size()) - 1;
  if (magnitude > 15) throw too_large(text, "exceeds the coordinate limit 10^15 in magnitude");
  if (-e10 > static_cast<long long>(kMaxNumberBits))
    throw too_large(text, "needs more than " + std::to_string(kMaxNumberBits) + " bits");
  mpz_class num(std::string(m), 10), p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(e10 < 0 ? -e10 : e10));
  Rational result = e10 >= 0 ? Rational(num * p10) : Rational(num, p10);
  result.canonicalize();
  return result;
}

static Rational parse_fraction(std::string_view text, std::string_view p, std::string_view q) {
  if (!all_digits(p) || !all_digits(q)) throw bad(text, "a fraction is digits/digits");
  mpz_class num(std::string(p), 10), den(std::string(q), 10);
  if (den == 0) throw bad(text, "zero denominator");
  Rational result(num, den);
  result.canonicalize();
  return result;
}

Rational parse_exact(std::string_view text) {
  std::string_view s = text;
  if (s.empty()) throw bad(text, "empty");
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  const size_t slash = s.find('/');
  Rational result = slash == std::string_view::npos ? parse_decimal(text, s)
                                                    : parse_fraction(text, s.substr(0, slash), s.substr(slash + 1));
  if (negative) result = -result;
  check_number_limits(result, text);
  return result;
}

namespace {
// IEEE 754 binary formats as MPFR exponent ranges (MPFR: x = 0.1b... * 2^e). Rounding to `prec`
// bits inside [emin, emax] then mpfr_subnormalize rounds to the format's grid exactly once,
// subnormals included (MPFR manual, mpfr_subnormalize).
struct Format {
  mpfr_prec_t prec;
  mpfr_exp_t emin, emax;
};
constexpr Format kBinary64{53, -1073, 1024};
constexpr Format kBinary32{24, -148, 128};

// Restores MPFR's (thread-local) exponent range on every exit path.
class ExponentRange {
 public:
  ExponentRange(mpfr_exp_t emin, mpfr_exp_t emax) : emin_(mpfr_get_emin()), emax_(mpfr_get_emax()) {
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
  }
  ~ExponentRange() {
    mpfr_set_emin(emin_);
    mpfr_set_emax(emax_);
  }

 private:
  mpfr_exp_t emin_, emax_;
};
}  // namespace

Rational apply_number_model(const Rational& x, NumberModel model) {
  if (model == NumberModel::decimal) return x;
  const Format fmt = model == NumberModel::binary64 ? kBinary64 : kBinary32;
  mpfr_t f;
  mpfr_init2(f, fmt.prec);
  bool overflow;
  {
    ExponentRange range(fmt.emin, fmt.emax);
    const int inex = mpfr_set_q(f, x.get_mpq_t(), MPFR_RNDN);
    mpfr_subnormalize(f, inex, MPFR_RNDN);
    overflow = mpfr_inf_p(f) != 0;
  }
  if (overflow) {
    mpfr_clear(f);
    throw Error(ErrorCode::number_too_large, to_string(x) + " overflows " + to_string(model));
  }
  Rational out;  // f = mant * 2^exp exactly
  if (!mpfr_zero_p(f)) {
    mpz_class mant;
    const mpfr_exp_t exp = mpfr_get_z_2exp(mant.get_mpz_t(), f);
    mpz_class pow2 = 1;
    mpz_mul_2exp(pow2.get_mpz_t(), pow2.get_mpz_t(), static_cast<mp_bitcnt_t>(exp < 0 ? -exp : exp));
    out = exp >= 0 ? Rational(mant * pow2) : Rational(mant, pow2);
    out.canonicalize();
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
