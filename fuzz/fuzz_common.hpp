// fuzz/fuzz_common.hpp — shared parts of the libFuzzer harnesses (issue #13, docs/robustness.md).
// A harness calls the library API on the input. packoracle::Error (a typed error) is a fine outcome,
// except ErrorCode::internal (exit 70 is a bug); any other exception escapes to libFuzzer (a crash),
// and a broken invariant aborts (FUZZ_CHECK).
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/rational.hpp"
#include "packoracle/shape.hpp"

#define FUZZ_CHECK(cond, what)                                                                   \
  do {                                                                                           \
    if (!(cond)) {                                                                               \
      std::fprintf(stderr, "fuzz invariant failed (%s:%d): %s\n", __FILE__, __LINE__, (what)); \
      std::abort();                                                                              \
    }                                                                                            \
  } while (0)

namespace fuzz {

// Runs body(); a typed packoracle::Error other than `internal` ends the input normally.
template <class F>
int guarded(F&& body) {
  try {
    body();
  } catch (const packoracle::Error& e) {
    if (e.code() == packoracle::ErrorCode::internal) {
      std::fprintf(stderr, "internal error: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}

// Reads the input as a stream of small values (decoders of the kernel targets).
class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  size_t left() const { return n_ - i_; }
  uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
  // an integer in [lo, hi]
  long range(long lo, long hi) { return lo + static_cast<long>(byte() % static_cast<unsigned>(hi - lo + 1)); }
  // a coordinate: mostly small lattice values; sometimes /2, /3, /7 fractions or an ulp-sized nudge,
  // so exact touching, near-collinear and non-lattice cases are reached
  packoracle::Rational coord(long span) {
    const long v = range(0, span);
    const uint8_t mode = byte() % 8;
    packoracle::Rational x(v);
    if (mode == 5) x += packoracle::ratio(1, 2);
    if (mode == 6) x += packoracle::ratio(range(1, 6), 7);
    if (mode == 7) {  // 2^-52 nudge (binary64 ulp of 1)
      mpq_class e(1);
      mpz_mul_2exp(e.get_den_mpz_t(), e.get_den_mpz_t(), 52);
      e.canonicalize();
      x += (byte() & 1) ? e : packoracle::Rational(-e);
    }
    return x;
  }

 private:
  const uint8_t* d_;
  size_t n_, i_ = 0;
};

// A small ring decoded from bytes: 3..max_n vertices; the points are ordered by angle about their
// mean (doubles order them only: the polygon is validated exactly by make_polygon afterwards),
// so most rings are simple, some are not (then make_polygon throws a typed error: fine).
packoracle::Ring ring(Bytes& in, long span, int max_n, const packoracle::Point2& offset);
// A validated polygon: outer ring plus (sometimes) one hole; throws packoracle::Error if invalid.
packoracle::Polygon polygon(Bytes& in, long span, int max_n, bool allow_hole,
                            const packoracle::Point2& offset = packoracle::Point2{0, 0});
// A probe point in [-pad, span + pad]² (lattice, halves, sevenths, nudges).
packoracle::Point2 point(Bytes& in, long span, long pad);

}  // namespace fuzz
