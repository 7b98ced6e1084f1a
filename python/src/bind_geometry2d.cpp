// Python bindings of the 2D model and kernels (issue #9): Polygon, Segment, Region, Nfp,
// FeasibleResult; nfp / ifp / feasible (§1.2–1.5) and the exact 2D tools (Booleans, predicates).
// Every kernel call runs with the GIL released.
#include "packoracle/booleans.hpp"
#include "packoracle/geometry2d_json.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "packoracle/region.hpp"
#include "python/src/pybind_common.hpp"

namespace packoracle::py {
namespace {

using namespace pybind11::literals;

std::string point_text(const Point2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

std::string ring_text(const Ring& r) {
  std::string s = "[";
  for (size_t i = 0; i < r.size(); ++i) s += (i ? ", " : "") + point_text(r[i]);
  return s + "]";
}

pyb::list ring_doc(const Ring& r) {
  pyb::list out;
  for (const Point2& p : r) out.append(pyb::make_tuple(rational_to_python(p.x), rational_to_python(p.y)));
  return out;
}

// {"outer": [(x, y), ...], "holes": [[...], ...]} with Fractions: the CLI's shape document.
pyb::dict polygon_doc(const Polygon& p) {
  pyb::dict d;
  d["outer"] = ring_doc(p.outer);
  pyb::list holes;
  for (const Ring& h : p.holes) holes.append(ring_doc(h));
  d["holes"] = holes;
  return d;
}

const char* location_name(Location l) {
  return l == Location::inside ? "inside" : l == Location::boundary ? "boundary" : "outside";
}

// FeasibleResult with the clearance it was computed for (its JSON document echoes it).
struct Feasible : FeasibleResult {
  Rational clearance;
};

Feasible run_feasible(const FeasibleProblem& pb) {
  if (pb.clearance < 0) throw Error(ErrorCode::invalid_argument, "clearance must be >= 0, got " + to_string(pb.clearance));
  Feasible out;
  static_cast<FeasibleResult&>(out) = feasible_set(pb);
  canonicalize(out.feasible);
  out.clearance = pb.clearance;
  return out;
}

Region canonical(Region r) {
  canonicalize(r);
  return r;
}

void bind_types(pyb::module_& m) {
  pyb::class_<Polygon>(m, "Polygon",
                       "A validated polygon with holes (§1.1): outer ring CCW, holes CW, exact vertices.\n"
                       "Polygon(outer, holes=()) validates like the CLI's shape reader (ShapeError otherwise).")
      .def(pyb::init([](Ring outer, std::vector<Ring> holes) { return make_polygon(std::move(outer), std::move(holes)); }),
           "outer"_a, "holes"_a = std::vector<Ring>{})
      .def_readonly("outer", &Polygon::outer, "outer ring, CCW, as tuples of Fraction")
      .def_readonly("holes", &Polygon::holes, "holes, each CW")
      .def_property_readonly("area", [](const Polygon& p) { return area(p); }, "exact area (outer minus holes)")
      .def("bounding_box", [](const Polygon& p) {
        const Box2 b = bounding_box(p);
        return pyb::make_tuple(b.min, b.max);
      }, "((xmin, ymin), (xmax, ymax)), exact")
      .def("translated", [](const Polygon& p, const Point2& t) { return translated(p, t); }, "t"_a)
      .def("rotated_quarter_turns", [](const Polygon& p, int k) { return rotated_quarter_turns(p, k); }, "k"_a,
           "rotated by k·90° counter-clockwise about the origin (exact)")
      .def("reflected", [](const Polygon& p) { return reflected(p); }, "the point reflection −P")
      .def("to_doc", &polygon_doc, "the CLI's shape document {'outer': ..., 'holes': ...} (Fractions)")
      .def("__eq__", [](const Polygon& a, const Polygon& b) { return a.outer == b.outer && a.holes == b.holes; })
      .def("__repr__", [](const Polygon& p) {
        std::string s = "Polygon(" + ring_text(p.outer);
        if (!p.holes.empty()) {
          s += ", holes=[";
          for (size_t i = 0; i < p.holes.size(); ++i) s += (i ? ", " : "") + ring_text(p.holes[i]);
          s += "]";
        }
        return s + ")";
      })
      .def(pyb::pickle([](const Polygon& p) { return pyb::make_tuple(p.outer, p.holes); },
                       [](pyb::tuple t) { return make_polygon(t[0].cast<Ring>(), t[1].cast<std::vector<Ring>>()); }));

  pyb::class_<Segment2>(m, "Segment", "A closed segment [a, b] with exact end points.")
      .def(pyb::init([](const Point2& a, const Point2& b) { return Segment2{a, b}; }), "a"_a, "b"_a)
      .def_readonly("a", &Segment2::a)
      .def_readonly("b", &Segment2::b)
      .def("__iter__", [](const Segment2& s) { return pyb::iter(pyb::make_tuple(s.a, s.b)); })
      .def("__eq__", [](const Segment2& s, const Segment2& t) { return s.a == t.a && s.b == t.b; })
      .def("__repr__", [](const Segment2& s) { return "Segment(" + point_text(s.a) + ", " + point_text(s.b) + ")"; });

  pyb::class_<Region>(m, "Region",
                      "A closed planar set (§1.3–1.4): 2D faces plus the segments and points outside them\n"
                      "(exact slots and exact fits live there). Canonical order as in docs/formats.md.")
      .def_readonly("faces", &Region::faces)
      .def_readonly("edges", &Region::edges)
      .def_readonly("points", &Region::points)
      .def("empty", &Region::empty)
      .def("__bool__", [](const Region& r) { return !r.empty(); })
      .def("contains", [](const Region& r, const Point2& p) { return contains_point(r, p); }, "p"_a,
           "is p in the closed set (exact)?")
      .def("to_json", [](const Region& r) { return dump(ifp_document(r)); },
           "the CLI's `ifp` document {\"ifp\": REGION} of this region")
      .def("__repr__", [](const Region& r) {
        return "Region(" + std::to_string(r.faces.size()) + " faces, " + std::to_string(r.edges.size()) + " edges, " +
               std::to_string(r.points.size()) + " points)";
      });

  pyb::class_<Nfp>(m, "Nfp",
                   "NFP(A, B) = A ⊕ (−B) (§1.2): `closure` (regular closed polygons) and the cracks where B+p\n"
                   "only touches A. B+p overlaps A iff p is in int(closure) and on no crack (`overlaps`).")
      .def_readonly("closure", &Nfp::closure)
      .def_readonly("crack_edges", &Nfp::crack_edges)
      .def_readonly("crack_points", &Nfp::crack_points)
      .def("overlaps", [](const Nfp& n, const Point2& p) { return in_overlap_locus(n, p); }, "p"_a,
           "do the interiors of A and B+p overlap (p in the open overlap locus)?")
      .def("to_json", [](const Nfp& n) { return dump(nfp_document(n)); }, "the CLI's `nfp` document (byte-identical)")
      .def("__repr__", [](const Nfp& n) {
        return "Nfp(" + std::to_string(n.closure.size()) + " closure faces, " + std::to_string(n.crack_edges.size()) +
               " crack edges, " + std::to_string(n.crack_points.size()) + " crack points)";
      });

  pyb::class_<Feasible>(m, "FeasibleResult",
                        "Closed feasible set F (§1.4) and its bottom-left point (§1.5); see docs/formats.md.")
      .def_readonly("feasible", &FeasibleResult::feasible)
      .def_readonly("clearance", &Feasible::clearance)
      .def("to_json", [](const Feasible& r) { return dump(to_json(r, r.clearance)); },
           "the CLI's `feasible` document (byte-identical)")
      .def_readonly("bottom_left", &FeasibleResult::bottom_left)
      .def_readonly("dimension", &FeasibleResult::dimension)
      .def_readonly("exact", &FeasibleResult::exact)
      .def_readonly("decided", &FeasibleResult::decided)
      .def_readonly("undecided_reason", &FeasibleResult::undecided_reason)
      .def("__repr__", [](const Feasible& r) {
        return std::string("FeasibleResult(bottom_left=") + (r.bottom_left ? point_text(*r.bottom_left) : "None") +
               ", dimension=" + std::to_string(r.dimension) + ", exact=" + (r.exact ? "True" : "False") +
               ", decided=" + (r.decided ? "True" : "False") + ")";
      });
}

}  // namespace
}  // namespace packoracle::py

PACKORACLE_PY_BIND_ORDERED(0, geometry2d_types) { packoracle::py::bind_types(m); }

PACKORACLE_PY_BIND(geometry2d) {
  using namespace packoracle;
  using namespace packoracle::py;
  using namespace pybind11::literals;
  // readers: the CLI's own (same validation, same typed errors)
  m.def("_read_shape_json", [](const std::string& text, const std::string& numbers, std::optional<long> item,
                               const std::string& where) {
    return read_shape(parse_json_exact(text, where), model_of(numbers), item, where);
  }, "text"_a, "numbers"_a, "item"_a, "where"_a);
  m.def("_read_shape_file", [](const std::string& path, const std::string& numbers, std::optional<long> item) {
    const NumberModel model = model_of(numbers);
    return released([&] { return read_shape(read_json_file(path), model, item, path); });
  }, "path"_a, "numbers"_a, "item"_a);
  m.def("_with_numbers", [](const Polygon& p, const std::string& numbers, std::optional<long> item) {
    return with_model(p, model_of(numbers), item);
  });
  // kernels
  m.def("_nfp", [](const Polygon& a, const Polygon& b) {
    return released([&] {
      Nfp n = nfp(a, b);
      Region c;  // canonical order, as the CLI writes it
      c.faces = std::move(n.closure);
      c.edges = std::move(n.crack_edges);
      c.points = std::move(n.crack_points);
      canonicalize(c);
      return Nfp{std::move(c.faces), std::move(c.edges), std::move(c.points)};
    });
  });
  m.def("_ifp", [](const Polygon& s, const Polygon& b, bool hull) {
    return released([&] { return canonical(hull ? ifp_hull(s, b) : ifp(s, b)); });
  });
  m.def("_feasible", [](const Polygon& sheet, const std::vector<Polygon>& obstacles, const Polygon& moving,
                        const Rational& clearance) {
    FeasibleProblem pb{sheet, obstacles, moving, clearance};
    return released([&] { return run_feasible(pb); });
  });
  // the CLI's problem reader (geometry2d_json.hpp): same keys, items and errors
  m.def("_feasible_doc", [](const std::string& text, const std::string& numbers, const std::string& where) {
    const FeasibleProblem pb = read_feasible_problem(parse_json_exact(text, where), model_of(numbers), where);
    return released([&] { return run_feasible(pb); });
  });
  m.def("_feasible_file", [](const std::string& path, const std::string& numbers) {
    const NumberModel model = model_of(numbers);
    return released([&] { return run_feasible(read_feasible_problem(read_json_file(path), model, path)); });
  });
  m.def("_bottom_left", [](const Region& r) { return bottom_left_point(r); });
  // exact tools (booleans.hpp, predicates.hpp)
  m.def("intersection", [](const Polygon& a, const Polygon& b) { return released([&] { return intersection(a, b); }); },
        "a"_a, "b"_a, "A ∩ B as regular closed polygons (exact)");
  m.def("union", [](const std::vector<Polygon>& parts) { return released([&] { return union_of(parts); }); }, "parts"_a,
        "the union of polygons (regular, exact)");
  m.def("difference", [](const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
    return released([&] { return difference(a, b); });
  }, "a"_a, "b"_a, "∪A minus ∪B (regular closure, exact)");
  m.def("intersection_area", [](const Polygon& a, const Polygon& b) { return released([&] { return intersection_area(a, b); }); },
        "a"_a, "b"_a);
  m.def("union_area", [](const std::vector<Polygon>& parts) { return released([&] { return union_area(parts); }); }, "parts"_a);
  m.def("total_area", [](const std::vector<Polygon>& parts) { return total_area(parts); }, "parts"_a);
  m.def("locate", [](const Point2& p, const Polygon& poly) { return location_name(locate(p, poly)); }, "p"_a, "polygon"_a,
        "'inside', 'boundary' or 'outside' (exact)");
  m.def("interiors_overlap", [](const Polygon& a, const Polygon& b) { return released([&] { return interiors_overlap(a, b); }); },
        "a"_a, "b"_a, "a witness point strictly inside both, or None when the interiors do not meet");
  m.def("touch", [](const Polygon& a, const Polygon& b) { return released([&] { return touch(a, b); }); }, "a"_a, "b"_a,
        "the closed sets meet and the interiors do not");
  m.def("intersects", [](const Polygon& a, const Polygon& b) { return released([&] { return intersects(a, b); }); }, "a"_a, "b"_a);
  m.def("contains", [](const Polygon& a, const Polygon& b) { return released([&] { return contains(a, b); }); }, "a"_a, "b"_a,
        "B ⊆ A as closed sets");
  m.def("clearance2", [](const Polygon& a, const Polygon& b) { return released([&] { return clearance2(a, b); }); }, "a"_a, "b"_a,
        "exact squared distance between the closed sets");
  m.def("interior_point", [](const Polygon& p) { return interior_point(p); }, "p"_a, "an exact point strictly inside");
}
