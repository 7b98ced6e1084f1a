// Machine-integer fast paths of parse_exact and apply_number_model (issue #12 goal B: no GMP
// allocation beyond the result on the common short literal). Both are exact integer arithmetic
// (no floating point): they return the same canonical rational as the general GMP/MPFR paths, or
// nothing when the input is outside their simple case (the caller then takes the general path,
// which also produces every error). Tested against the general paths in tests/core/prop_number_fast.cpp.
#pragma once
#include <string_view>

#include "packoracle/rational.hpp"

namespace packoracle::detail {

// s = the unsigned part of a decimal literal: digits [ "." digits ] [ (e|E) [sign] digits ].
// Writes the exact value into out and returns true when every significant digit fits a 64-bit
// integer, the scale fits, and the value is within the limits; otherwise false (out untouched).
bool parse_decimal_fast(std::string_view s, bool negative, Rational& out);

// x rounded to nearest-even in `prec` bits (24 or 53) when |num| < 2^64 and den < 2^64 (then no
// subnormal or overflow case exists for binary32/binary64); false otherwise.
bool round_to_binary_fast(const Rational& x, int prec, Rational& out);

// The general paths, exposed for the tests (the oracle of the fast paths).
Rational parse_exact_general(std::string_view text);
Rational apply_number_model_general(const Rational& x, NumberModel model);


// parse_exact(text) then apply_number_model(·, model), written into `out` (issue #12 goal B: the
// short-literal case reuses out's limbs and the scratch's, no allocation). Same value, same errors.
inline void read_exact_into(std::string_view text, NumberModel model, Rational& out, Rational& scratch) {
  std::string_view s = text;
  const bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  const bool sign_ok = !s.empty() && s[0] != '+' && s[0] != '-';
  if (model == NumberModel::decimal) {
    if (!(sign_ok && parse_decimal_fast(s, negative, out))) out = parse_exact_general(text);
    return;
  }
  if (!(sign_ok && parse_decimal_fast(s, negative, scratch))) scratch = parse_exact_general(text);
  if (!round_to_binary_fast(scratch, model == NumberModel::binary64 ? 53 : 24, out)) out = apply_number_model_general(scratch, model);
}

}  // namespace packoracle::detail
