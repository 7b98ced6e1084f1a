// fuzz_number — the exact number parser parse_exact (docs/formats.md "Numbers").
// Invariants: (1) the canonical text to_string(x) re-parses to x; (2) for the decimal grammar
// (no '/'), glibc's correctly rounded strtod / strtof, an independent parser, consumes the whole
// text and its value equals apply_number_model(x, binary64 / binary32).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "fuzz/fuzz_common.hpp"

using namespace packoracle;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // longer literals only repeat digits
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzz::guarded([&] {
    const Rational x = parse_exact(text);
    FUZZ_CHECK(parse_exact(to_string(x)) == x, "to_string(x) does not re-parse to x");
    if (text.find('/') != std::string::npos) return;
    FUZZ_CHECK(std::string(text.c_str()) == text, "accepted a NUL byte");
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(text.c_str(), &end);
    FUZZ_CHECK(end == text.c_str() + text.size(), "strtod does not consume an accepted literal");
    FUZZ_CHECK(std::isfinite(d), "accepted literal overflows binary64");
    FUZZ_CHECK(apply_number_model(x, NumberModel::binary64) == Rational(d), "binary64 rounding differs from strtod");
    end = nullptr;
    const float f = std::strtof(text.c_str(), &end);
    FUZZ_CHECK(end == text.c_str() + text.size(), "strtof does not consume an accepted literal");
    FUZZ_CHECK(apply_number_model(x, NumberModel::binary32) == Rational(static_cast<double>(f)),
               "binary32 rounding differs from strtof");
  });
}
