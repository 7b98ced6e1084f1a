// Exact self-intersection of a triangle soup (issue #4, mesh-check): box broad phase
// (CGAL::box_self_intersection_d over closed outward-rounded boxes of the exact coordinates), then
// per candidate pair the fk filter of selfx_filter.cpp (issue #12) and, where it cannot decide,
// exact Epeck predicates, with the adjacency rules of CGAL PMP's
// do_faces_intersect (self_intersections.h) applied to shared vertex INDICES:
//   3 shared: a duplicate face — intersecting;
//   2 shared (edge uv, apexes c, d): intersecting iff coplanar and c, d on the same side of uv;
//   1 shared (v; t1 = vab, t2 = vcd): intersecting iff segment cd meets t1 or segment ab meets t2;
//   0 shared: intersecting iff the closed triangles meet (touching counts).
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <limits>

#include "packoracle/mesh_check.hpp"
#include "src/geom3d/cgal_convert3.hpp"
#include "src/geom3d/selfx_filter.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

namespace {
using cgal3::K;
using cgal3::P3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

bool repeated(const std::array<std::uint32_t, 3>& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }

// The exact rules (Epeck), for pairs the filter leaves open.
template <class Pt>
bool exact_pair(const std::array<std::uint32_t, 3>& a, const std::array<std::uint32_t, 3>& b, int shared, int ia,
                int ib, Pt&& pt) {
  if (shared == 3) return true;
  if (shared == 2) {
    // the apex of each triangle = its corner not in the shared edge
    int ca = -1, cb = -1;
    for (int i = 0; i < 3; ++i) {
      if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) ca = i;
      if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) cb = i;
    }
    const P3 &u = pt(a[(ca + 1) % 3]), &v = pt(a[(ca + 2) % 3]), &c = pt(a[ca]), &d = pt(b[cb]);
    return CGAL::coplanar(u, v, c, d) && CGAL::coplanar_orientation(u, v, c, d) == CGAL::POSITIVE;
  }
  const K::Triangle_3 t1(pt(a[0]), pt(a[1]), pt(a[2])), t2(pt(b[0]), pt(b[1]), pt(b[2]));
  if (shared == 1) {
    const K::Segment_3 s1(pt(a[(ia + 1) % 3]), pt(a[(ia + 2) % 3]));
    const K::Segment_3 s2(pt(b[(ib + 1) % 3]), pt(b[(ib + 2) % 3]));
    return CGAL::do_intersect(t1, s2) || CGAL::do_intersect(t2, s1);
  }
  return CGAL::do_intersect(t1, t2);
}
}  // namespace

namespace selfx {
thread_local Stats g_stats;
}

namespace {
std::vector<std::pair<long, long>> pairs_impl(const Mesh& m, bool filtered) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  const std::size_t nv = m.vertices.size();
  const selfx::Images im = selfx::images(m);  // issue #12: the fk filter decides most pairs
  // Epeck points only for the vertices of pairs the filter leaves open (lazy: the conversion of
  // every vertex cost as much as the whole filtered pass)
  std::vector<P3> pts(nv);
  std::vector<char> have(nv, 0);
  auto pt = [&](std::uint32_t i) -> const P3& {
    if (!have[i]) pts[i] = cgal3::to_cgal(m.vertices[i]), have[i] = 1;
    return pts[i];
  };
  std::vector<Box> boxes;
  boxes.reserve(m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    if (repeated(t) || ((!filtered || selfx::maybe_collinear(im, f)) && K::Collinear_3()(pt(t[0]), pt(t[1]), pt(t[2]))))
      continue;  // degenerate faces are reported by check_mesh
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::numeric_limits<double>::infinity(), hi[d] = -lo[d];
      for (auto v : t) {  // outward-rounded: the box contains the exact triangle (filtered_kernel.md §8)
        const fk::FNum& c = d == 0 ? im.v[v].x : d == 1 ? im.v[v].y : im.v[v].z;
        lo[d] = std::min(lo[d], fk::lower(c));
        hi[d] = std::max(hi[d], fk::upper(c));
      }
    }
    boxes.emplace_back(lo, hi, f);
  }
  std::vector<std::pair<long, long>> out;
  long candidates = 0, exact = 0;
  auto test = [&](const Box& b1, const Box& b2) {
    std::size_t f = b1.info(), g = b2.info();
    if (f > g) std::swap(f, g);
    const auto &a = m.faces[f], &b = m.faces[g];
    int shared = 0, ia = -1, ib = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i] == b[j]) {
          ++shared;
          ia = i;
          ib = j;
        }
    ++candidates;
    const selfx::Answer fa = filtered ? selfx::pair(im, m, f, g, shared, ia, ib) : selfx::Answer::unknown;
    bool hit = fa == selfx::Answer::hit;
    if (fa == selfx::Answer::unknown) {
      ++exact;
      hit = exact_pair(a, b, shared, ia, ib, pt);
    }
    if (hit) out.emplace_back(static_cast<long>(f), static_cast<long>(g));
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  selfx::g_stats = {candidates, exact};
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}
}  // namespace

std::vector<std::pair<long, long>> self_intersecting_pairs(const Mesh& m) { return pairs_impl(m, true); }

namespace selfx {
std::vector<std::pair<long, long>> pairs_unfiltered(const Mesh& m) { return pairs_impl(m, false); }
}  // namespace selfx

}  // namespace packoracle
