// packoracle._core: the compiled part of the Python module (issue #9). The numbers, the typed
// errors and the registry of binding files; each command's bindings live in their own bind_*.cpp.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <new>

#include "python/src/pybind_common.hpp"

namespace packoracle::py {

std::vector<BinderEntry>& binders() {
  static std::vector<BinderEntry> all;
  return all;
}

namespace {

pyb::object& fraction_type() {
  static pyb::object* t = new pyb::object(pyb::module_::import("fractions").attr("Fraction"));
  return *t;
}
pyb::object& decimal_type() {
  static pyb::object* t = new pyb::object(pyb::module_::import("decimal").attr("Decimal"));
  return *t;
}

mpz_class mpz_of(pyb::handle py_int) {
  const std::string text = pyb::str(py_int);
  return mpz_class(text, 10);
}

pyb::object py_int_of(const mpz_class& z) {
  const std::string text = z.get_str(16);
  return pyb::reinterpret_steal<pyb::object>(PyLong_FromString(text.c_str(), nullptr, 16));
}

Rational checked(Rational q, const std::string& text) {
  q.canonicalize();
  check_number_limits(q, text);
  return q;
}

}  // namespace

bool rational_from_python(pyb::handle src, Rational& out) {
  if (PyBool_Check(src.ptr())) return false;  // True is not a coordinate
  if (PyLong_Check(src.ptr())) {
    out = parse_exact(std::string(pyb::str(src)));
    return true;
  }
  if (PyFloat_Check(src.ptr())) {
    const double d = PyFloat_AsDouble(src.ptr());
    if (!std::isfinite(d))
      throw Error(ErrorCode::bad_number, "the float " + std::string(pyb::str(pyb::repr(src))) + " is not a number packoracle reads");
    const pyb::tuple nd = src.attr("as_integer_ratio")();  // the float's exact binary64 value
    Rational q(mpz_of(nd[0]), mpz_of(nd[1]));
    out = checked(q, std::string(pyb::str(pyb::repr(src))));
    return true;
  }
  if (pyb::isinstance<pyb::str>(src)) {
    out = parse_exact(src.cast<std::string>());
    return true;
  }
  if (pyb::isinstance(src, fraction_type())) {
    Rational q(mpz_of(src.attr("numerator")), mpz_of(src.attr("denominator")));
    out = checked(q, std::string(pyb::str(src)));
    return true;
  }
  if (pyb::isinstance(src, decimal_type())) {  // exact decimal text ("NaN" -> bad_number)
    out = parse_exact(std::string(pyb::str(src)));
    return true;
  }
  return false;
}

pyb::object rational_to_python(const Rational& q) {
  return fraction_type()(py_int_of(q.get_num()), py_int_of(q.get_den()));
}

NumberModel model_of(const std::string& name) { return parse_number_model(name); }

Polygon with_model(const Polygon& p, NumberModel model, std::optional<long> item) {
  if (model == NumberModel::decimal) return p;
  auto ring = [&](const Ring& r) {
    Ring out;
    for (const Point2& v : r) out.push_back({apply_number_model(v.x, model), apply_number_model(v.y, model)});
    return out;
  };
  std::vector<Ring> holes;
  for (const Ring& h : p.holes) holes.push_back(ring(h));
  return make_polygon(ring(p.outer), std::move(holes), item);
}

namespace {

// packoracle::Error -> the packoracle.errors class of its code (errors.py: one class per family).
void raise_typed(const char* code, const std::string& message, std::optional<long> item, std::optional<long> vertex) {
  pyb::object make = pyb::module_::import("packoracle.errors").attr("_from_core");
  pyb::object exc = make(code, message, item ? pyb::object(pyb::int_(*item)) : pyb::object(pyb::none()),
                         vertex ? pyb::object(pyb::int_(*vertex)) : pyb::object(pyb::none()));
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
}

void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const Error& e) {
    raise_typed(to_string(e.code()), e.message(), e.item(), e.vertex());
  } catch (const std::bad_alloc&) {  // as the CLI: a memory limit makes the answer undecided
    raise_typed("resource_limit", "out of memory", std::nullopt, std::nullopt);
  }
}

}  // namespace

}  // namespace packoracle::py

PYBIND11_MODULE(_core, m) {
  using namespace packoracle::py;
  m.doc() = "packoracle exact kernels (issue #9); use the package `packoracle`, not this module";
  m.attr("version") = PACKORACLE_VERSION;
  pyb::register_exception_translator(&translate_errors);
  auto& all = binders();
  std::stable_sort(all.begin(), all.end(), [](const BinderEntry& a, const BinderEntry& b) { return a.order < b.order; });
  for (const BinderEntry& b : all) b.fn(m);
  m.def("_parse_exact", [](const std::string& text) { return packoracle::parse_exact(text); },
        "the exact value of a number text (the CLI grammar, docs/formats.md)");
  m.def("_apply_numbers", [](const packoracle::Rational& x, const std::string& model) {
    return packoracle::apply_number_model(x, model_of(model));
  });
}
