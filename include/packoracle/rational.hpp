// packoracle/rational.hpp — exact numbers (design card, "exactness contract").
// Number model: every value is an exact GMP rational (mpq_class, which is also what
// CGAL::Exact_rational is with CGAL_USE_GMPXX). Input text is parsed exactly; doubles appear only
// beside exact values in output, never in a decision.
#pragma once
#include <gmpxx.h>

#include <string>
#include <string_view>

namespace packoracle {

using Rational = mpq_class;

// How input numbers are read (`--numbers`, issue #2):
//   decimal  – the exact value of the text ("0.1" is 1/10);
//   binary64 – the double nearest to that value (what a C#/C++ packer held);
//   binary32 – the float nearest to it (what jagua-rs/sparrow, which parse f32, held).
enum class NumberModel { decimal, binary64, binary32 };
NumberModel parse_number_model(std::string_view name);  // throws Error(invalid_argument)
const char* to_string(NumberModel model);

// Limits on the exact reduced value of an input number: outside them it is rejected as
// number_too_large (never a hang; the exponent's size alone never decides).
constexpr double kMaxAbsCoordinate = 1e15;   // |x| must be <= 10^15
constexpr size_t kMaxNumberBits = 4096;      // bits of numerator or denominator

// Parses the number grammar of docs/formats.md exactly:
//   [+-] ( digits [. [digits]] | . digits ) [(e|E) [+-] digits]   or   [+-] digits / digits
// ("-12.5e-3", "3", "1.", ".5", "1e0000001", "3/7"). Throws Error(bad_number / number_too_large).
// No whitespace, no "nan"/"inf", no hex.
Rational parse_exact(std::string_view text);

// Rounds an exact value to the nearest binary64/binary32 value (ties to even, rounded once onto
// the format's grid, subnormals included) and returns that float's exact value. decimal returns
// x unchanged. Throws number_too_large on overflow.
Rational apply_number_model(const Rational& x, NumberModel model);

// p/q reduced. Use this, never mpq_class(p, q): GMP does not reduce that one, and a non-reduced
// mpq breaks equality tests.
inline Rational ratio(long p, long q) {
  Rational r(p, q);
  r.canonicalize();
  return r;
}

// x − m·⌊x/m⌋, exactly: in [0, m) for m > 0 (angles in degrees: floor_mod(θ, 360)).
Rational floor_mod(const Rational& x, const Rational& m);

// Canonical text: "n" for integers, "p/q" reduced otherwise (q > 0).
std::string to_string(const Rational& x);
// The double nearest to x (for display only, beside the exact text).
double to_double(const Rational& x);

// Checks the magnitude/bit-size limits above; throws number_too_large.
void check_number_limits(const Rational& x, std::string_view text);

}  // namespace packoracle
