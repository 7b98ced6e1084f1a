// Exact decimal parser and number models (issue #2, "core/"). GMP parses integers and p/q
// but not decimals, so the decimal form is assembled here as digits · 10^e exactly.
#include "packoracle/rational.hpp"

#include <mpfr.h>

#include <cctype>
#include <cmath>

#include "packoracle/error.hpp"
#include "src/core/number_fast.hpp"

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


// ---- machine-integer fast paths (issue #12 goal B; src/core/number_fast.hpp) -------------------
namespace detail {

namespace {
using u64 = unsigned long long;
using u128 = unsigned __int128;
static_assert(sizeof(unsigned long) == 8, "mpz_set_ui must take 64 bits");
constexpr u64 kPow10[20] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
                            100000000ull, 1000000000ull, 10000000000ull, 100000000000ull, 1000000000000ull,
                            10000000000000ull, 100000000000000ull, 1000000000000000ull, 10000000000000000ull,
                            100000000000000000ull, 1000000000000000000ull, 10000000000000000000ull};
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// out = ±num / den (already coprime, den > 0): the canonical mpq, set limb by limb.
void set_ratio(Rational& out, u64 num, u64 den, bool negative) {
  mpz_set_ui(mpq_numref(out.get_mpq_t()), static_cast<unsigned long>(num));
  mpz_set_ui(mpq_denref(out.get_mpq_t()), static_cast<unsigned long>(den));
  if (negative) mpz_neg(mpq_numref(out.get_mpq_t()), mpq_numref(out.get_mpq_t()));
}
}  // namespace

bool parse_decimal_fast(std::string_view s, bool negative, Rational& out) {
  const char *p = s.data(), *end = p + s.size();
  u64 m = 0;
  long frac = 0;  // digits after '.'
  bool any = false;
  for (; p < end && is_digit(*p); ++p, any = true) {
    if (m >= kPow10[18]) return false;  // would overflow 64 bits: general path
    m = 10 * m + static_cast<u64>(*p - '0');
  }
  if (p < end && *p == '.') {
    for (++p; p < end && is_digit(*p); ++p, ++frac, any = true) {
      if (m >= kPow10[18]) return false;
      m = 10 * m + static_cast<u64>(*p - '0');
    }
  }
  if (!any) return false;
  long e = 0;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eneg = false;
    if (p < end && (*p == '+' || *p == '-')) eneg = *p++ == '-';
    if (p == end) return false;
    for (; p < end && is_digit(*p); ++p) {
      if (e >= 100000) return false;  // a long exponent: general path
      e = 10 * e + (*p - '0');
    }
    if (eneg) e = -e;
  }
  if (p != end) return false;  // not the simple grammar: the general path decides (or rejects)
  if (m == 0) {
    out = 0;
    return true;
  }
  long k = frac - e;  // value = m · 10^-k
  while (k > 0 && m % 10 == 0) m /= 10, --k;
  if (k <= 0) {
    if (-k > 15) return false;
    const u128 v = static_cast<u128>(m) * kPow10[-k];
    if (v > kPow10[15]) return false;  // beyond the coordinate limit: the general path throws
    set_ratio(out, static_cast<u64>(v), 1, negative);
    return true;
  }
  if (k > 19) return false;
  // reduce m / (2^k 5^k): m has no factor 10 left, so at most one of 2, 5 divides it
  u64 den2 = static_cast<u64>(k), den5 = static_cast<u64>(k);
  while (den2 > 0 && (m & 1) == 0) m >>= 1, --den2;
  while (den5 > 0 && m % 5 == 0) m /= 5, --den5;
  u64 den = u64(1) << den2;
  for (u64 i = 0; i < den5; ++i) den *= 5;  // 2^a 5^b ≤ 10^19 < 2^64
  if (static_cast<u128>(m) > static_cast<u128>(kPow10[15]) * den) return false;
  set_ratio(out, m, den, negative);
  return true;
}

bool round_to_binary_fast(const Rational& x, int prec, Rational& out) {
  const mpz_srcptr num = x.get_num_mpz_t(), den = x.get_den_mpz_t();
  if (mpz_size(num) > 1 || mpz_size(den) != 1) return false;
  if (mpz_sgn(num) == 0) {
    out = 0;
    return true;
  }
  // 2^-64 < |x| < 2^64: a normal number of binary32 and binary64, never an overflow
  const u64 n = mpz_getlimbn(num, 0), d = mpz_getlimbn(den, 0);
  const int e0 = (64 - __builtin_clzll(n)) - (64 - __builtin_clzll(d));  // 2^(e0−1) < n/d < 2^(e0+1)
  int s = prec - e0;                                                      // q = ⌊n 2^s / d⌋ ∈ [2^(p−1), 2^(p+1))
  u128 N = n, D = d;
  if (s >= 0) N <<= s;   // < 2^(p + bits(d)) ≤ 2^117
  else D <<= -s;         // < 2^(bits(n)) ≤ 2^64
  u64 q = static_cast<u64>(N / D);
  const u128 r = N % D;
  bool up;
  if (q >> prec) {  // p+1 bits: drop one, round on it and the remainder (ties to even)
    const bool guard = q & 1, sticky = r != 0;
    q >>= 1, --s;
    up = guard && (sticky || (q & 1));
  } else {
    up = 2 * r > D || (2 * r == D && (q & 1));
  }
  q += up;  // value = q · 2^-s exactly (q = 2^p after a carry is still representable)
  const int t = __builtin_ctzll(q);
  q >>= t, s -= t;
  const bool negative = mpz_sgn(num) < 0;
  if (s > 0) {
    set_ratio(out, q, 1, negative);
    mpz_mul_2exp(mpq_denref(out.get_mpq_t()), mpq_denref(out.get_mpq_t()), static_cast<mp_bitcnt_t>(s));
  } else {
    set_ratio(out, q, 1, negative);
    mpz_mul_2exp(mpq_numref(out.get_mpq_t()), mpq_numref(out.get_mpq_t()), static_cast<mp_bitcnt_t>(-s));
  }
  return true;
}

}  // namespace detail

Rational detail::parse_exact_general(std::string_view text) {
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

Rational parse_exact(std::string_view text) {
  std::string_view s = text;
  const bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  Rational out;
  if (!s.empty() && s[0] != '+' && s[0] != '-' && detail::parse_decimal_fast(s, negative, out)) return out;
  return detail::parse_exact_general(text);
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
  Rational out;
  if (detail::round_to_binary_fast(x, model == NumberModel::binary64 ? 53 : 24, out)) return out;
  return detail::apply_number_model_general(x, model);
}

Rational detail::apply_number_model_general(const Rational& x, NumberModel model) {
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
