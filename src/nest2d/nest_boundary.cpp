// Boundary mode (§1.6; issue #8; docs/nest.md §9): rim contact, occupied arcs, score, acceptance.
// Number model: exact rationals; lengths are sums of square roots compared exactly.
#include "src/nest2d/nest_boundary.hpp"

#include <algorithm>

#include "packoracle/predicates.hpp"

namespace packoracle::nest::detail {

namespace {

// √q when q is the square of a rational, else false.
bool rational_sqrt(const Rational& q, Rational& out) {
  if (sgn(q) == 0) return out = 0, true;
  if (!mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t())) return false;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  out = Rational(n, d);
  out.canonicalize();
  return true;
}

template <class F>
void for_each_edge(const Polygon& p, F f) {
  auto ring = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
}

Rational dot(const Point2& u, const Point2& v) { return u.x * v.x + u.y * v.y; }
Rational cross(const Point2& u, const Point2& v) { return u.x * v.y - u.y * v.x; }

// q within τ of the line through a with direction d (|d|² = len2): cross(d, q − a)² ≤ τ²·|d|²
bool near_line(const Point2& a, const Point2& d, const Rational& len2, const Rational& tol2, const Point2& q) {
  const Rational c = cross(d, {q.x - a.x, q.y - a.y});
  return sgn(tol2) == 0 ? sgn(c) == 0 : c * c <= tol2 * len2;
}

}  // namespace

void SqrtSum::add(const Rational& coef, const Rational& radicand) {
  if (sgn(coef) == 0 || sgn(radicand) == 0) return;
  Rational& c = terms[radicand];
  c += coef;
  if (sgn(c) == 0) terms.erase(radicand);
}

SqrtSum& SqrtSum::operator+=(const SqrtSum& o) {
  for (const auto& [r, c] : o.terms) add(c, r);
  return *this;
}

SqrtSum SqrtSum::scaled(const Rational& k) const {
  SqrtSum s;
  for (const auto& [r, c] : terms) s.add(c * k, r);
  return s;
}

SqrtSum operator-(const SqrtSum& a, const SqrtSum& b) {
  SqrtSum s = a;
  s += b.scaled(-1);
  return s;
}

int SqrtSum::sign() const {
  // rational fast path: perfect-square radicands fold into one rational; one-signed sums decide
  Rational rat = 0;
  std::vector<std::pair<Rational, Rational>> irr;
  for (const auto& [r, c] : terms) {
    Rational s;
    if (rational_sqrt(r, s)) rat += c * s;
    else irr.emplace_back(c, r);
  }
  if (irr.empty()) return sgn(rat);
  bool pos = sgn(rat) >= 0, neg = sgn(rat) <= 0;
  for (const auto& t : irr) pos = pos && sgn(t.first) > 0, neg = neg && sgn(t.first) < 0;
  if (pos) return 1;
  if (neg) return -1;
  if (sgn(rat) != 0) irr.emplace_back(rat, Rational(1));
  return sign_sqrt_sum_core(irr);
}

Intervals union_of(Intervals v) {
  std::sort(v.begin(), v.end());
  Intervals out;
  for (const auto& iv : v) {
    if (!(iv.first < iv.second)) continue;
    if (!out.empty() && iv.first <= out.back().second) {
      if (iv.second > out.back().second) out.back().second = iv.second;
    } else {
      out.push_back(iv);
    }
  }
  return out;
}

Rational measure(const Intervals& v) {
  Rational m = 0;
  for (const auto& iv : v) m += iv.second - iv.first;
  return m;
}

Rational measure_of_intersection(const Intervals& a, const Intervals& b) {
  Rational m = 0;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Rational& lo = std::max(a[i].first, b[j].first);
    const Rational& hi = std::min(a[i].second, b[j].second);
    if (lo < hi) m += hi - lo;
    if (a[i].second < b[j].second) ++i;
    else ++j;
  }
  return m;
}

Rim make_rim(const Polygon& region, const Rational& tolerance) {
  Rim rim;
  rim.tol = tolerance;
  rim.tol2 = tolerance * tolerance;
  for_each_edge(region, [&](const Point2& a, const Point2& b) {
    if (a == b) return;
    rim.edges.push_back({a, b});
    const Point2 d{b.x - a.x, b.y - a.y};
    rim.len2.push_back(dot(d, d));
  });
  return rim;
}

SqrtSum rim_length(const Rim& rim) {
  SqrtSum s;
  for (const Rational& l2 : rim.len2) s.add(1, l2);
  return s;
}

SqrtSum perimeter(const Polygon& p) {
  SqrtSum s;
  for_each_edge(p, [&](const Point2& a, const Point2& b) {
    const Point2 d{b.x - a.x, b.y - a.y};
    s.add(1, dot(d, d));
  });
  return s;
}

std::vector<Intervals> rim_contact(const Rim& rim, const Polygon& placed) {
  std::vector<Intervals> out(rim.edges.size());
  const Box2 pb = bounding_box(placed);
  const Rational& t = rim.tol;  // a contact edge meets e's box grown by τ
  for (size_t e = 0; e < rim.edges.size(); ++e) {
    const Point2& a = rim.edges[e].a;
    const Point2& b = rim.edges[e].b;
    if (std::max(a.x, b.x) + t < pb.min.x || std::min(a.x, b.x) - t > pb.max.x || std::max(a.y, b.y) + t < pb.min.y ||
        std::min(a.y, b.y) - t > pb.max.y)
      continue;
    const Point2 d{b.x - a.x, b.y - a.y};
    Intervals iv;
    for_each_edge(placed, [&](const Point2& u, const Point2& v) {
      if (u == v || !near_line(a, d, rim.len2[e], rim.tol2, u) || !near_line(a, d, rim.len2[e], rim.tol2, v)) return;
      Rational tu = dot({u.x - a.x, u.y - a.y}, d) / rim.len2[e], tv = dot({v.x - a.x, v.y - a.y}, d) / rim.len2[e];
      if (tv < tu) std::swap(tu, tv);
      const Rational lo = std::max(tu, Rational(0)), hi = std::min(tv, Rational(1));
      if (lo < hi) iv.emplace_back(lo, hi);
    });
    out[e] = union_of(std::move(iv));
  }
  return out;
}

SqrtSum arc_length(const Rim& rim, const std::vector<Intervals>& per_edge) {
  SqrtSum s;
  for (size_t e = 0; e < per_edge.size(); ++e) s.add(measure(per_edge[e]), rim.len2[e]);
  return s;
}

BoundaryScore boundary_score(const Rim& rim, const Occupancy& occ, const std::vector<Intervals>& contact) {
  BoundaryScore s;
  for (size_t e = 0; e < contact.size(); ++e) {
    if (contact[e].empty()) continue;
    const Rational c = measure(contact[e]);
    const Rational o = e < occ.per_edge.size() ? measure_of_intersection(contact[e], occ.per_edge[e]) : Rational(0);
    s.contact.add(c, rim.len2[e]);
    s.score.add(c - 2 * o, rim.len2[e]);
  }
  return s;
}

void occupy(Occupancy& occ, const std::vector<Intervals>& contact) {
  if (occ.per_edge.size() < contact.size()) occ.per_edge.resize(contact.size());
  for (size_t e = 0; e < contact.size(); ++e) {
    if (contact[e].empty()) continue;
    Intervals v = occ.per_edge[e];
    v.insert(v.end(), contact[e].begin(), contact[e].end());
    occ.per_edge[e] = union_of(std::move(v));
  }
}

bool rim_full(const Rim& rim, const Occupancy& occ) {
  if (occ.per_edge.size() < rim.edges.size()) return false;
  for (size_t e = 0; e < rim.edges.size(); ++e)
    if (measure(occ.per_edge[e]) != 1) return false;
  return true;
}

bool accepted(const SqrtSum& contact, const Rational& kappa, const SqrtSum& part_perimeter, const SqrtSum& rim_perimeter) {
  return (contact - part_perimeter.scaled(kappa)).sign() >= 0 || (contact - rim_perimeter.scaled(kappa)).sign() >= 0;
}

}  // namespace packoracle::nest::detail
