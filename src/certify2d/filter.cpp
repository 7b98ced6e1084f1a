// Floating-point filter for the certify narrow phase (docs/certify2d.md §4): certified signs of
// orientation determinants from doubles with explicit error bounds (Shewchuk-style a-priori
// bound, as in src/geom2d/predicates.cpp, but on coordinates converted once per placed item).
#include "src/certify2d/filter.hpp"

#include <algorithm>
#include <cmath>

namespace packoracle::certify::detail {

namespace {
constexpr double kU = 1.1102230246251565e-16;  // 2^-53
constexpr double kTiny = 1e-300;

// Certified sign of orient(a, b, c), or 2 when the filter cannot decide.
inline int fsign(const FPoly& P, int a, int b, const FPoly& Q, int c) {
  const double ax = P.x[a], ay = P.y[a], bx = P.x[b], by = P.y[b], cx = Q.x[c], cy = Q.y[c];
  const double d1 = bx - ax, d2 = cy - ay, d3 = by - ay, d4 = cx - ax;
  const double e1 = P.ex[a] + P.ex[b] + kU * std::fabs(d1), e2 = P.ey[a] + Q.ey[c] + kU * std::fabs(d2);
  const double e3 = P.ey[a] + P.ey[b] + kU * std::fabs(d3), e4 = P.ex[a] + Q.ex[c] + kU * std::fabs(d4);
  const double p1 = d1 * d2, p2 = d3 * d4, det = p1 - p2;
  const double bound = (std::fabs(d1) * e2 + std::fabs(d2) * e1 + e1 * e2 + kU * std::fabs(p1) +
                        std::fabs(d3) * e4 + std::fabs(d4) * e3 + e3 * e4 + kU * std::fabs(p2) +
                        kU * std::fabs(det)) * 1.001 + kTiny;
  if (!std::isfinite(det) || !std::isfinite(bound)) return 2;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

struct FEdge {
  int a, b;
  double x0, y0, x1, y1;
};

std::vector<FEdge> edges_near(const FPoly& p, const FBox& box) {
  std::vector<FEdge> out;
  for (const auto& e : p.edges) {
    const int a = e.first, b = e.second;
    FEdge f{a, b, std::min(p.x[a] - p.ex[a], p.x[b] - p.ex[b]), std::min(p.y[a] - p.ey[a], p.y[b] - p.ey[b]),
            std::max(p.x[a] + p.ex[a], p.x[b] + p.ex[b]), std::max(p.y[a] + p.ey[a], p.y[b] + p.ey[b])};
    if (f.x0 <= box.x1 && box.x0 <= f.x1 && f.y0 <= box.y1 && box.y0 <= f.y1) out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const FEdge& u, const FEdge& v) { return u.x0 < v.x0 || (u.x0 == v.x0 && u.a < v.a); });
  return out;
}

}  // namespace

FPoly make_fpoly(const Polygon& p) {
  FPoly f;
  auto add_ring = [&](const Ring& r) {
    const int base = static_cast<int>(f.x.size());
    for (const Point2& v : r) {
      const double x = v.x.get_d(), y = v.y.get_d();
      f.x.push_back(x);
      f.y.push_back(y);
      f.ex.push_back(2 * kU * std::fabs(x) + kTiny);
      f.ey.push_back(2 * kU * std::fabs(y) + kTiny);
    }
    const int n = static_cast<int>(r.size());
    for (int i = 0; i < n; ++i) f.edges.push_back({base + i, base + (i + 1) % n});
  };
  add_ring(p.outer);
  for (const Ring& h : p.holes) add_ring(h);
  f.box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < f.x.size(); ++i) {
    f.box.x0 = std::min(f.box.x0, f.x[i] - f.ex[i]);
    f.box.y0 = std::min(f.box.y0, f.y[i] - f.ey[i]);
    f.box.x1 = std::max(f.box.x1, f.x[i] + f.ex[i]);
    f.box.y1 = std::max(f.box.y1, f.y[i] + f.ey[i]);
  }
  // one more relative ulp outward for the subtraction/addition above
  auto out = [](double v, double dir) { return std::nextafter(std::nextafter(v, dir), dir); };
  f.box = {out(f.box.x0, -INFINITY), out(f.box.y0, -INFINITY), out(f.box.x1, INFINITY), out(f.box.y1, INFINITY)};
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
    for (size_t j = 0; j < eb.size() && eb[j].x0 <= e.x1; ++j) {
      const FEdge& f = eb[j];
      if (f.x1 < e.x0 || f.y1 < e.y0 || e.y1 < f.y0) continue;
      const int o1 = fsign(A, e.a, e.b, B, f.a), o2 = fsign(A, e.a, e.b, B, f.b);
      if (o1 != 2 && o2 != 2 && o1 == o2) continue;  // f strictly on one side of line(e)
      const int o3 = fsign(B, f.a, f.b, A, e.a), o4 = fsign(B, f.a, f.b, A, e.b);
      if (o3 != 2 && o4 != 2 && o3 == o4) continue;  // e strictly on one side of line(f)
      if (o1 != 2 && o2 != 2 && o3 != 2 && o4 != 2) return BoundaryRelation::crossing;  // o1=−o2, o3=−o4
      unknown = true;
    }
  }
  return unknown ? BoundaryRelation::unknown : BoundaryRelation::disjoint;
}

}  // namespace packoracle::certify::detail
