// Helpers shared by the test files.
#pragma once
#include <cstdlib>
#include <sstream>
#include <string>

#include "packoracle/json_io.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::test {

// Use in a test body (or a void helper): records the skip and returns.
#define PACKORACLE_SKIP(reason)                                                             \
  do {                                                                                     \
    std::ostringstream packoracle_skip_reason_;                                            \
    packoracle_skip_reason_ << reason;                                                     \
    ::packoracle::test::note_skip(packoracle_skip_reason_.str());                          \
    return;                                                                                \
  } while (0)

inline Rational Q(const char* s) { return parse_exact(s); }
inline Point2 P(const char* x, const char* y) { return {Q(x), Q(y)}; }
inline Point2 P(long x, long y) { return {Rational(x), Rational(y)}; }
inline Point2 P(int x, int y) { return {Rational(x), Rational(y)}; }
inline Polygon rect(long x0, long y0, long x1, long y1) {
  return make_polygon({P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)}, {});
}
inline Polygon shape_from_json(const std::string& text) {
  return read_shape(parse_json_exact(text, "test"), NumberModel::decimal, std::nullopt, "shape");
}
// Root of the shared real data (PACKORACLE_DATA or the default beside the checkout).
inline std::string data_root() {
  if (const char* d = std::getenv("PACKORACLE_DATA")) return d;
  return PACKORACLE_DATA_DEFAULT;
}
inline std::string fixture(const std::string& name) { return std::string(PACKORACLE_FIXTURES) + "/" + name; }

// Skipped is not passed (issue #14): prints "SKIP: reason" and makes the test executable exit 77
// (CTest SKIP_RETURN_CODE) unless a test failed; .ci/run fails on any skip. Defined in tests/main.cpp.
void note_skip(const std::string& reason);

}  // namespace packoracle::test

#include <ostream>
namespace packoracle {
// RapidCheck prints counterexamples with these (found by ADL).
inline void showValue(const Point2& p, std::ostream& os) { os << "[\"" << to_string(p.x) << "\", \"" << to_string(p.y) << "\"]"; }
inline void showValue(const Polygon& p, std::ostream& os) { os << to_json(p).dump(); }
}  // namespace packoracle
