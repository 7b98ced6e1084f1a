// Floating-point filter for the certify narrow phase (docs/certify2d.md §4): certified signs of
// orientation determinants from the one filtered kernel (docs/filtered_kernel.md), on vertex
// images converted once per placed item.
#include "src/certify2d/filter.hpp"

#include <algorithm>
#include <cmath>

namespace packoracle::certify::detail {

namespace {

// Certified sign of orient(a, b, c), or fk::kUnknown.
inline int fsign(const FPoly& P, int a, int b, const FPoly& Q, int c) { return fk::orient(P.v[a], P.v[b], Q.v[c]); }

struct FEdge {
  int a, b;
  FBox box;
};

std::vector<FEdge> edges_near(const FPoly& p, const FBox& box) {
  std::vector<FEdge> out;
  for (const auto& e : p.edges) {
    const int a = e.first, b = e.second;
    const FEdge f{a, b, fk::box(p.v[a], p.v[b])};
    if (fk::meet(f.box, box)) out.push_back(f);
  }
  std::sort(out.begin(), out.end(),
            [](const FEdge& u, const FEdge& v) { return u.box.x0 < v.box.x0 || (u.box.x0 == v.box.x0 && u.a < v.a); });
  return out;
}

}  // namespace

FPoly make_fpoly(const Polygon& p) {
  FPoly f;
  auto add_ring = [&](const Ring& r) {
    const int base = static_cast<int>(f.v.size());
    f.ring_start.push_back(static_cast<int>(f.edges.size()));
    for (const Point2& q : r) f.v.push_back(fk::approx(q));
    const int n = static_cast<int>(r.size());
    for (int i = 0; i < n; ++i) f.edges.push_back({base + i, base + (i + 1) % n});
  };
  add_ring(p.outer);
  for (const Ring& h : p.holes) add_ring(h);
  f.box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const fk::FPoint& q : f.v) f.box = fk::join(f.box, fk::box(q));
  return f;
}

FPoly placed_fpoly(const FPoly& item, int k, const fk::FPoint& t) {
  FPoly f;
  f.edges = item.edges;
  f.ring_start = item.ring_start;
  f.v.reserve(item.v.size());
  f.box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const fk::FPoint& q : item.v) {
    fk::FPoint r = q;  // image of the rotated vertex: same rule as rotated_quarter_turns
    switch (k) {
      case 1: r = {-q.y, q.x, q.ey, q.ex}; break;
      case 2: r = {-q.x, -q.y, q.ex, q.ey}; break;
      case 3: r = {q.y, -q.x, q.ey, q.ex}; break;
      default: break;
    }
    f.v.push_back(fk::translate(r, t));
    f.box = fk::join(f.box, fk::box(f.v.back()));
  }
  return f;
}

BoundaryRelation boundary_relation(const FPoly& A, const FPoly& B) {
  const FBox common{std::max(A.box.x0, B.box.x0), std::max(A.box.y0, B.box.y0), std::min(A.box.x1, B.box.x1),
                    std::min(A.box.y1, B.box.y1)};
  if (common.x0 > common.x1 || common.y0 > common.y1) return BoundaryRelation::disjoint;
  const auto ea = edges_near(A, common), eb = edges_near(B, common);
  bool unknown = false;
  // both lists sorted by x0: for each edge of A, scan edges of B whose x-range can meet it
  for (const FEdge& e : ea) {
    for (size_t j = 0; j < eb.size() && eb[j].box.x0 <= e.box.x1; ++j) {
      const FEdge& f = eb[j];
      if (!fk::meet(e.box, f.box)) continue;
      const int o1 = fsign(A, e.a, e.b, B, f.a), o2 = fsign(A, e.a, e.b, B, f.b);
      if (o1 != fk::kUnknown && o2 != fk::kUnknown && o1 == o2) continue;  // f strictly on one side of line(e)
      const int o3 = fsign(B, f.a, f.b, A, e.a), o4 = fsign(B, f.a, f.b, A, e.b);
      if (o3 != fk::kUnknown && o4 != fk::kUnknown && o3 == o4) continue;  // e strictly on one side of line(f)
      if (o1 != fk::kUnknown && o2 != fk::kUnknown && o3 != fk::kUnknown && o4 != fk::kUnknown) return BoundaryRelation::crossing;  // o1=−o2, o3=−o4
      unknown = true;
    }
  }
  return unknown ? BoundaryRelation::unknown : BoundaryRelation::disjoint;
}

int locate_off_boundary(const fk::FPoint& p, const FPoly& poly) {
  const size_t nr = poly.ring_start.size();
  for (size_t r = 0; r < nr; ++r) {
    const size_t e0 = static_cast<size_t>(poly.ring_start[r]);
    const size_t e1 = r + 1 < nr ? static_cast<size_t>(poly.ring_start[r + 1]) : poly.edges.size();
    int winding = 0;
    for (size_t k = e0; k < e1; ++k) {
      const fk::FPoint &a = poly.v[poly.edges[k].first], &b = poly.v[poly.edges[k].second];
      const int ya = fk::cmp_y(a, p), yb = fk::cmp_y(b, p);  // sign(a.y − p.y), sign(b.y − p.y)
      if (ya == fk::kUnknown || yb == fk::kUnknown) return fk::kUnknown;
      // locate's rule: a.y ≤ p.y < b.y with p left of a→b: +1; b.y ≤ p.y < a.y with p right: −1.
      // Inside that y-span p is not on the edge, so its orientation is not 0.
      if (ya <= 0 && yb > 0) {
        const int o = fk::orient(a, b, p);
        if (o == fk::kUnknown) return fk::kUnknown;
        winding += o > 0;
      } else if (ya > 0 && yb <= 0) {
        const int o = fk::orient(a, b, p);
        if (o == fk::kUnknown) return fk::kUnknown;
        winding -= o < 0;
      }
    }
    const bool in_ring = winding != 0;
    if (r == 0 && !in_ring) return 0;  // outside the outer ring
    if (r > 0 && in_ring) return 0;    // in a hole
  }
  return 1;
}

}  // namespace packoracle::certify::detail
