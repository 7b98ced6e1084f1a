// reduce_degrees' integer path (issue #12 goal B) against floor_mod(deg, 360) (GMP division) and
// against hand values.
#include <catch2/catch.hpp>

#include "packoracle/certify2d.hpp"

using namespace packoracle;

TEST_CASE("reduce_degrees: integer angles without GMP division = floor_mod", "[certify][rotation]") {
  for (long d = -1500; d <= 1500; ++d) CHECK(certify::reduce_degrees(Rational(d)) == floor_mod(Rational(d), Rational(360)));
  // around the long range (built from mpz: beyond the input limit of parse_exact)
  for (const char* t : {"9223372036854775807", "-9223372036854775808", "9223372036854775808", "-9223372036854775809"}) {
    const Rational x{mpz_class(t)};
    CHECK(certify::reduce_degrees(x) == floor_mod(x, Rational(360)));
  }
  for (const char* t : {"-720", "-0", "359.999", "-0.5", "1e15", "-1e15", "-180.0", "1/3", "-7/2"}) {
    const Rational x = parse_exact(t);
    CHECK(certify::reduce_degrees(x) == floor_mod(x, Rational(360)));
  }
  CHECK(certify::reduce_degrees(Rational(-180)) == 180);
  CHECK(certify::reduce_degrees(Rational(-1)) == 359);
  CHECK(certify::reduce_degrees(Rational(720)) == 0);
}
