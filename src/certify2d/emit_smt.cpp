// SMT-LIB2 certificate of a 2D layout (issue #5): see include/packoracle/emit_smt.hpp.
// Encoding (all exact rationals): for each polygon P (rings: outer + holes) and each OPEN slab
// x_k < x < x_{k+1} between consecutive distinct vertex x-coordinates of P, the edges of P that
// span the slab are pairwise non-crossing there (P is a validated simple polygon with holes and
// all its vertices lie on slab boundaries), so they are totally ordered by y. By the crossing
// number rule, the interior of P inside the slab is the union of the OPEN trapezoids between the
// 1st and 2nd, 3rd and 4th, ... edges; the closed P inside the slab is the union of the closed
// ones. Points on the lines x = x_k are not encoded; they are not needed because the set
//   E = ∪_{i<j} (int P_i ∩ int P_j) ∪ ∪_i (int P_i \ C)
// is open (C closed), and a non-empty open set is not covered by finitely many vertical lines:
// E ≠ ∅ ⇔ E contains a point whose x is no vertex x-coordinate of any polygon. The problem
// asserts exactly that, so it is sat ⇔ E ≠ ∅ ⇔ the layout is infeasible.
#include "packoracle/emit_smt.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include "packoracle/error.hpp"

namespace packoracle {
namespace {

// SMT-LIB term of an exact rational: "n", "(/ p q)", negatives "(- t)".
std::string smt_num(const Rational& r) {
  if (sgn(r) < 0) return "(- " + smt_num(Rational(-r)) + ")";
  if (r.get_den() == 1) return r.get_num().get_str();
  return "(/ " + r.get_num().get_str() + " " + r.get_den().get_str() + ")";
}

std::string smt_int(const mpz_class& z) {
  if (sgn(z) < 0) return "(- " + mpz_class(-z).get_str() + ")";
  return z.get_str();
}

struct Edge {
  Point2 a, b;  // a.x < b.x (vertical edges never span an open slab)
};

// The linear form L(x, y) = A x + B y + C with coprime integer coefficients and B > 0, positive
// exactly when (x, y) is strictly above the line through the edge.
std::string above_form(const Edge& e) {
  Rational A = -(e.b.y - e.a.y), B = e.b.x - e.a.x, C = (e.b.y - e.a.y) * e.a.x - B * e.a.y;
  mpz_class l = 1, g = 0;
  for (const Rational* c : {&A, &B, &C}) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c->get_den().get_mpz_t());
  const mpz_class a0 = Rational(A * l).get_num(), b0 = Rational(B * l).get_num(), c0 = Rational(C * l).get_num();
  for (const mpz_class* z : {&a0, &b0, &c0}) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z->get_mpz_t());
  const mpz_class a = a0 / g, b = b0 / g, c = c0 / g;  // b > 0, so g > 0
  std::vector<std::string> terms;
  if (a != 0) terms.push_back(a == 1 ? "x" : "(* " + smt_int(a) + " x)");
  terms.push_back(b == 1 ? "y" : "(* " + smt_int(b) + " y)");
  if (c != 0) terms.push_back(smt_int(c));
  if (terms.size() == 1) return terms[0];
  std::string t = "(+";
  for (const std::string& s : terms) t += " " + s;
  return t + ")";
}

Rational y_at(const Edge& e, const Rational& x) {
  return e.a.y + (e.b.y - e.a.y) * (x - e.a.x) / (e.b.x - e.a.x);
}

std::vector<const Ring*> rings_of(const Polygon& p) {
  std::vector<const Ring*> rings{&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  return rings;
}

std::vector<Rational> vertex_xs(const Polygon& p) {
  std::vector<Rational> xs;
  for (const Ring* r : rings_of(p))
    for (const Point2& v : *r) xs.push_back(v.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  return xs;
}

// The body of "(x, y) ∈ int P" (strict = true) or "(x, y) ∈ P, closed" (strict = false), exact
// for every x that is not a vertex x-coordinate of P.
std::string slab_formula(const Polygon& p, bool strict, const std::string& what) {
  std::vector<Edge> edges;
  for (const Ring* r : rings_of(p)) {
    const std::size_t n = r->size();
    for (std::size_t i = 0; i < n; ++i) {
      Point2 u = (*r)[i], v = (*r)[(i + 1) % n];
      if (u.x == v.x) continue;
      if (v.x < u.x) std::swap(u, v);
      edges.push_back({u, v});
    }
  }
  const std::vector<Rational> xs = vertex_xs(p);
  std::ostringstream out;
  out << "(or";
  std::size_t slabs = 0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const Rational &x0 = xs[k], &x1 = xs[k + 1];
    const Rational xm = (x0 + x1) / 2;
    std::vector<const Edge*> span;
    for (const Edge& e : edges)
      if (e.a.x <= x0 && e.b.x >= x1) span.push_back(&e);
    if (span.empty()) continue;
    std::sort(span.begin(), span.end(),
              [&](const Edge* a, const Edge* b) { return y_at(*a, xm) < y_at(*b, xm); });
    // Non-crossing check: strictly ordered at the middle, weakly at both slab ends.
    for (std::size_t i = 0; i + 1 < span.size(); ++i)
      if (!(y_at(*span[i], xm) < y_at(*span[i + 1], xm)) || y_at(*span[i + 1], x0) < y_at(*span[i], x0) ||
          y_at(*span[i + 1], x1) < y_at(*span[i], x1))
        throw Error(ErrorCode::invalid_argument,
                    "emit_smt_layout: edges of " + what + " cross inside the slab x in (" +
                        to_string(x0) + ", " + to_string(x1) + "): polygon not validated");
    if (span.size() % 2 != 0)
      throw Error(ErrorCode::invalid_argument,
                  "emit_smt_layout: " + what + " has an odd number of edges over a slab: polygon not closed");
    const char* lo = strict ? ">" : ">=";
    const char* hi = strict ? "<" : "<=";
    out << "\n    (and (< " << smt_num(x0) << " x) (< x " << smt_num(x1) << ") (or";
    for (std::size_t i = 0; i < span.size(); i += 2)
      out << " (and (" << lo << " " << above_form(*span[i]) << " 0) (" << hi << " "
          << above_form(*span[i + 1]) << " 0))";
    out << "))";
    ++slabs;
  }
  if (slabs == 0) return "false";
  out << ")";
  return out.str();
}

bool open_boxes_meet(const Box2& a, const Box2& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

}  // namespace

std::string emit_smt_layout(const Polygon& container, const std::vector<Polygon>& items, const SmtLayoutExtras& extras) {
  if (items.size() > kMaxSmtLayoutItems)
    throw Error(ErrorCode::invalid_argument, "--emit-smt accepts at most " +
                                                 std::to_string(kMaxSmtLayoutItems) + " items, the layout has " +
                                                 std::to_string(items.size()));
  std::ostringstream out;
  out << "; packoracle certify --emit-smt: layout feasibility as SMT-LIB2 (QF_LRA), " << items.size()
      << " items.\n"
         "; unsat <=> the layout is FEASIBLE: no point lies in the interiors of two items, nor in the\n"
         "; interior of an item and outside the closed container, nor in the interiors of an item and a\n"
         "; zone forbidden to it, and the counting checks (demand, stock, orientation) hold (counts_ok).\n"
         "; Touching is allowed; spacing and margin are not encoded (the CLI refuses them).\n"
         "; sat <=> infeasible; append (get-model) for a witness point (x, y).\n"
         "; in_<i>: interior of item i; container: the closed container. Each is encoded exactly on\n"
         "; the OPEN vertical slabs between its consecutive vertex x-coordinates (the edges over a\n"
         "; slab are ordered by y; the interior is the union of the open trapezoids between the\n"
         "; 1st/2nd, 3rd/4th, ... edges, the closed polygon the union of the closed ones). Lines\n"
         "; x = vertex x-coordinate are excluded: the infeasibility set is OPEN, and a non-empty open\n"
         "; set is not contained in finitely many vertical lines, so excluding them is exact.\n"
         "; Coordinates are the exact rationals of the placed polygons (issue #5, docs/proofs.md).\n"
         "(set-option :produce-models true)\n"
         "(set-logic QF_LRA)\n";
  for (std::size_t i = 0; i < items.size(); ++i)
    out << "(define-fun in_" << i << " ((x Real) (y Real)) Bool\n  "
        << slab_formula(items[i], true, "item " + std::to_string(i)) << ")\n";
  out << "(define-fun container ((x Real) (y Real)) Bool\n  " << slab_formula(container, false, "the container")
      << ")\n";
  for (std::size_t z = 0; z < extras.zones.size(); ++z)
    out << "(define-fun zone_" << z << " ((x Real) (y Real)) Bool\n  "
        << slab_formula(extras.zones[z], true, "zone " + std::to_string(z)) << ")\n";
  // counting checks as ground facts (issue #14): counts_ok is false iff one fails
  out << "(define-fun counts_ok () Bool (and true";
  for (const SmtLayoutExtras::Count& c : extras.counts)
    out << "\n  (" << (c.at_most ? "<=" : "=") << " " << c.placed << " " << c.required << ") ; " << c.what;
  for (const SmtLayoutExtras::Orientation& o : extras.orientations) {
    out << "\n  (or false";
    for (const Rational& a : o.allowed) out << " (= " << smt_num(o.rotation) << " " << smt_num(a) << ")";
    out << ") ; orientation of item " << o.item;
  }
  out << "\n  ))\n";  // on its own line: the facts end with comments
  out << "(declare-const x Real)\n(declare-const y Real)\n";
  // x avoids every vertex x-coordinate (see the argument above)
  std::vector<Rational> all_xs = vertex_xs(container);
  for (const Polygon& p : extras.zones) {
    std::vector<Rational> xs = vertex_xs(p);
    all_xs.insert(all_xs.end(), xs.begin(), xs.end());
  }
  for (const Polygon& p : items) {
    std::vector<Rational> xs = vertex_xs(p);
    all_xs.insert(all_xs.end(), xs.begin(), xs.end());
  }
  std::sort(all_xs.begin(), all_xs.end());
  all_xs.erase(std::unique(all_xs.begin(), all_xs.end()), all_xs.end());
  out << "(assert (and";
  for (const Rational& v : all_xs) out << " (not (= x " << smt_num(v) << "))";
  out << "))\n";
  // the witness: two item interiors, or an item interior outside the container
  std::vector<Box2> boxes;
  for (const Polygon& p : items) boxes.push_back(bounding_box(p));
  out << "(assert (or (not counts_ok)";
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = i + 1; j < items.size(); ++j)
      if (open_boxes_meet(boxes[i], boxes[j]))  // otherwise the interiors cannot meet
        out << "\n  (and (in_" << i << " x y) (in_" << j << " x y))";
  for (std::size_t i = 0; i < items.size(); ++i)
    out << "\n  (and (in_" << i << " x y) (not (container x y)))";
  for (const auto& [i, z] : extras.forbidden) {
    if (i >= items.size() || z >= extras.zones.size())
      throw Error(ErrorCode::invalid_argument, "emit_smt_layout: forbidden zone pair out of range");
    out << "\n  (and (in_" << i << " x y) (zone_" << z << " x y))";
  }
  out << "))\n(check-sat)\n";
  return out.str();
}

std::string emit_smt_certificate(const certify::Layout& L, const certify::Report& r) {
  if (L.containers.size() != 1) throw Error(ErrorCode::invalid_argument, "--emit-smt needs a layout with one container");
  // exact polygons only: the enclosure midpoint of an irrational rotation is not the item
  for (const certify::InexactRotation& v : r.inexact_rotations)
    throw Error(ErrorCode::invalid_argument, "--emit-smt needs exact placements (item " + std::to_string(v.item) +
                                                 " has a rotation that is not a multiple of 90 degrees)");
  SmtLayoutExtras ex;
  const certify::Container& c = L.containers[0];
  for (const certify::Zone& z : c.zones) ex.zones.push_back(z.shape);
  std::vector<long> count(L.items.size(), 0);
  for (size_t i = 0; i < L.placements.size(); ++i) {
    const certify::Placement& pl = L.placements[i];
    // zone rule (docs/certify2d.md §2.6): min_quality q may overlap zones of quality >= q only
    std::optional<long> q = pl.placed ? std::nullopt : L.items[pl.item].min_quality;
    for (size_t z = 0; z < c.zones.size(); ++z)
      if (!q || c.zones[z].quality < *q) ex.forbidden.push_back({i, z});
    if (pl.placed) continue;
    ++count[pl.item];
    if (const auto& allowed = L.items[pl.item].orientations) {
      SmtLayoutExtras::Orientation o;
      o.item = i;
      o.rotation = certify::reduce_degrees(pl.rotation_deg);
      for (const Rational& a : *allowed) o.allowed.push_back(certify::reduce_degrees(a));
      ex.orientations.push_back(std::move(o));
    }
  }
  if (L.demand_rule == certify::DemandRule::exact) {
    for (size_t t = 0; t < L.items.size(); ++t)
      ex.counts.push_back({"demand of item " + L.items[t].id, count[t], L.items[t].demand, false});
  } else if (L.max_total_items) {
    ex.counts.push_back({"total placed, at most", static_cast<long>(L.placements.size()), *L.max_total_items, true});
  }
  if (L.kind == certify::LayoutKind::bins && c.stock >= 0) ex.counts.push_back({"stock of bin " + c.id, 1, c.stock, true});
  return emit_smt_layout(c.shape, r.figure.placed, ex);
}

}  // namespace packoracle
