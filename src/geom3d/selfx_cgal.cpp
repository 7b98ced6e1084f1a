// Exact self-intersection of a triangle soup (issue #4, mesh-check): box broad phase
// (CGAL::box_self_intersection_d over closed boxes enclosing the exact coordinates), then exact
// Epeck predicates per candidate pair, with the adjacency rules of CGAL PMP's
// do_faces_intersect (self_intersections.h) applied to shared vertex INDICES:
//   3 shared: a duplicate face — intersecting;
//   2 shared (edge uv, apexes c, d): intersecting iff coplanar and c, d on the same side of uv;
//   1 shared (v; t1 = vab, t2 = vcd): intersecting iff segment cd meets t1 or segment ab meets t2;
//   0 shared: intersecting iff the closed triangles meet (touching counts).
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

#include "packoracle/mesh_check.hpp"
#include "src/geom3d/cgal_convert3.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

namespace {
using cgal3::K;
using cgal3::P3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

bool repeated(const std::array<std::uint32_t, 3>& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }
}  // namespace

std::vector<std::pair<long, long>> self_intersecting_pairs(const Mesh& m) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  const std::size_t nv = m.vertices.size();
  std::vector<P3> pts;
  pts.reserve(nv);
  std::vector<std::array<double, 6>> iv(nv);  // enclosing intervals of the exact coordinates
  for (std::size_t i = 0; i < nv; ++i) {
    const Point3& p = m.vertices[i];
    pts.push_back(cgal3::to_cgal(p));
    const auto x = CGAL::to_interval(p.x), y = CGAL::to_interval(p.y), z = CGAL::to_interval(p.z);
    iv[i] = {x.first, y.first, z.first, x.second, y.second, z.second};
  }
  std::vector<Box> boxes;
  std::vector<char> skip(m.faces.size(), 0);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    if (repeated(t) || K::Collinear_3()(pts[t[0]], pts[t[1]], pts[t[2]])) {
      skip[f] = 1;  // degenerate faces are reported by check_mesh
      continue;
    }
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min({iv[t[0]][d], iv[t[1]][d], iv[t[2]][d]});
      hi[d] = std::max({iv[t[0]][d + 3], iv[t[1]][d + 3], iv[t[2]][d + 3]});
    }
    boxes.emplace_back(lo, hi, f);
  }
  std::vector<std::pair<long, long>> out;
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
    bool hit = false;
    if (shared == 3) {
      hit = true;
    } else if (shared == 2) {
      // the apex of each triangle = its corner not in the shared edge
      int ca = -1, cb = -1;
      for (int i = 0; i < 3; ++i) {
        if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) ca = i;
        if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) cb = i;
      }
      const P3 &u = pts[a[(ca + 1) % 3]], &v = pts[a[(ca + 2) % 3]], &c = pts[a[ca]], &d = pts[b[cb]];
      hit = CGAL::coplanar(u, v, c, d) && CGAL::coplanar_orientation(u, v, c, d) == CGAL::POSITIVE;
    } else if (shared == 1) {
      const K::Triangle_3 t1(pts[a[0]], pts[a[1]], pts[a[2]]), t2(pts[b[0]], pts[b[1]], pts[b[2]]);
      const K::Segment_3 s1(pts[a[(ia + 1) % 3]], pts[a[(ia + 2) % 3]]);
      const K::Segment_3 s2(pts[b[(ib + 1) % 3]], pts[b[(ib + 2) % 3]]);
      hit = CGAL::do_intersect(t1, s2) || CGAL::do_intersect(t2, s1);
    } else {
      const K::Triangle_3 t1(pts[a[0]], pts[a[1]], pts[a[2]]), t2(pts[b[0]], pts[b[1]], pts[b[2]]);
      hit = CGAL::do_intersect(t1, t2);
    }
    if (hit) out.emplace_back(static_cast<long>(f), static_cast<long>(g));
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace packoracle
