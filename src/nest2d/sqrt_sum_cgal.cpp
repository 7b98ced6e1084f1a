// The exact sign of Σ aᵢ·√rᵢ (boundary mode, src/nest2d/nest_boundary.hpp) by CGAL's CORE::Expr,
// whose sign() is exact (separation bounds; zero decided exactly). Used only when the rational fast
// path of SqrtSum::sign cannot decide. Number model: exact rationals in, exact sign out.
#include <CGAL/CORE/Expr.h>

#include "packoracle/resource_limits.hpp"
#include "src/nest2d/nest_boundary.hpp"

namespace packoracle::nest::detail {

int sign_sqrt_sum_core(const std::vector<std::pair<Rational, Rational>>& coef_radicand) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  CORE::Expr sum(0);
  for (const auto& [a, r] : coef_radicand) {
    const CORE::Expr ea(CORE::BigRat(a.get_mpq_t())), er(CORE::BigRat(r.get_mpq_t()));
    sum = sum + ea * CORE::sqrt(er);
  }
  return sum.sign();
}

}  // namespace packoracle::nest::detail
