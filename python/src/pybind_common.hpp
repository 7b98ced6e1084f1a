// Shared parts of the Python module packoracle._core (issue #9, "The Python module"):
//  * type casters: packoracle::Rational <-> fractions.Fraction, Point2 <-> (Fraction, Fraction),
//    Point3 <-> (Fraction, Fraction, Fraction);
//  * released(f): runs a kernel with the GIL released;
//  * PACKORACLE_PY_BIND(name) { ... }: registers one command's bindings (one file per command, no
//    central list: python/src/*.cpp are globbed by cmake/post/python.cmake).
// Number model (docs/python.md): an exact value leaving C++ is a fractions.Fraction, never a float.
// A value entering accepts Fraction, int, a decimal/fraction string ("0.1" = 1/10, "3/7") or a float,
// which means its exact binary64 value (0.1 -> 3602879701896397/36028797018963968).
#pragma once
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/mesh.hpp"
#include "packoracle/rational.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::py {

namespace pyb = pybind11;

// Exact value of a Python number (Fraction, int, str, float, decimal.Decimal). Throws
// packoracle::Error(bad_number / number_too_large) for "nan", inf, bad text or values beyond the
// CLI's limits (rational.hpp); returns false (TypeError) for anything that is not a number.
bool rational_from_python(pyb::handle src, Rational& out);
pyb::object rational_to_python(const Rational& q);

// Runs f() with the GIL released (kernels touch no Python object).
template <class F>
auto released(F&& f) -> decltype(f()) {
  pyb::gil_scoped_release nogil;
  return f();
}

// Self-registration of binding files (PACKORACLE_PY_BIND). `order` sorts them: types the others
// use (order 0) are bound first.
using Binder = void (*)(pyb::module_&);
struct BinderEntry {
  int order;
  const char* name;
  Binder fn;
};
std::vector<BinderEntry>& binders();
struct Registrar {
  Registrar(int order, const char* name, Binder fn) { binders().push_back({order, name, fn}); }
};

NumberModel model_of(const std::string& name);  // "decimal" | "binary64" | "binary32"
// The polygon with every coordinate read under `model` and re-validated (typed inputs get the same
// --numbers treatment as documents).
Polygon with_model(const Polygon& p, NumberModel model, std::optional<long> item);

}  // namespace packoracle::py

#define PACKORACLE_PY_BIND_ORDERED(order, name)                                                     \
  static void packoracle_py_bind_##name(::pybind11::module_& m);                                    \
  static ::packoracle::py::Registrar packoracle_py_registrar_##name(order, #name, &packoracle_py_bind_##name); \
  static void packoracle_py_bind_##name(::pybind11::module_& m)
#define PACKORACLE_PY_BIND(name) PACKORACLE_PY_BIND_ORDERED(10, name)

namespace pybind11::detail {

template <>
struct type_caster<packoracle::Rational> {
  PYBIND11_TYPE_CASTER(packoracle::Rational, const_name("fractions.Fraction"));
  bool load(handle src, bool) { return packoracle::py::rational_from_python(src, value); }
  static handle cast(const packoracle::Rational& q, return_value_policy, handle) {
    return packoracle::py::rational_to_python(q).release();
  }
};

// A point is a tuple of exact coordinates; any 2-sequence of numbers is accepted.
template <>
struct type_caster<packoracle::Point2> {
  PYBIND11_TYPE_CASTER(packoracle::Point2, const_name("tuple[fractions.Fraction, fractions.Fraction]"));
  bool load(handle src, bool) {
    if (!isinstance<sequence>(src) || isinstance<str>(src)) return false;
    sequence s = reinterpret_borrow<sequence>(src);
    if (s.size() != 2) return false;
    return packoracle::py::rational_from_python(s[0], value.x) && packoracle::py::rational_from_python(s[1], value.y);
  }
  static handle cast(const packoracle::Point2& p, return_value_policy, handle) {
    return make_tuple(packoracle::py::rational_to_python(p.x), packoracle::py::rational_to_python(p.y)).release();
  }
};

template <>
struct type_caster<packoracle::Point3> {
  PYBIND11_TYPE_CASTER(packoracle::Point3,
                       const_name("tuple[fractions.Fraction, fractions.Fraction, fractions.Fraction]"));
  bool load(handle src, bool) {
    if (!isinstance<sequence>(src) || isinstance<str>(src)) return false;
    sequence s = reinterpret_borrow<sequence>(src);
    if (s.size() != 3) return false;
    return packoracle::py::rational_from_python(s[0], value.x) && packoracle::py::rational_from_python(s[1], value.y) &&
           packoracle::py::rational_from_python(s[2], value.z);
  }
  static handle cast(const packoracle::Point3& p, return_value_policy, handle) {
    return make_tuple(packoracle::py::rational_to_python(p.x), packoracle::py::rational_to_python(p.y),
                      packoracle::py::rational_to_python(p.z))
        .release();
  }
};

}  // namespace pybind11::detail
