// proxy-check (issue #4): exact union volumes by corefinement patch sums (detail3d::union_volume,
// no Boolean result mesh), exact convex hulls (CGAL::convex_hull_3 with Epeck), exact
// signed-tetrahedra volumes; mesh_union / mesh_difference / mesh_intersection for library users. Convexity test: a valid
// solid P is convex iff vol(conv P) = vol(P) (P ⊆ conv P, both closures of their interiors).
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/convex_hull_3.h>

#include <map>

#include "packoracle/mesh_check.hpp"
#include "packoracle/proxy_check.hpp"
#include "src/geom3d/cgal_convert3.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {
namespace {

using cgal3::K;
using cgal3::SM;
using cgal3::to_cgal;
using cgal3::to_sm;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh from_sm(const SM& sm) {
  Mesh m;
  std::map<SM::Vertex_index, std::uint32_t> id;
  for (auto v : sm.vertices()) {
    const K::Point_3& p = sm.point(v);
    id[v] = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({CGAL::exact(p.x()), CGAL::exact(p.y()), CGAL::exact(p.z())});
  }
  for (auto f : sm.faces()) {
    std::vector<std::uint32_t> idx;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) idx.push_back(id.at(v));
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) m.faces.push_back({idx[0], idx[k], idx[k + 1]});
  }
  return m;
}

enum class Op { unite, subtract, intersect };

Mesh boolean(const Mesh& a, const Mesh& b, Op op) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  if (a.faces.empty()) return op == Op::unite ? b : Mesh{};
  if (b.faces.empty()) return op == Op::intersect ? Mesh{} : a;
  SM x = to_sm(a), y = to_sm(b), out;
  bool ok = false;
  switch (op) {
    case Op::unite: ok = PMP::corefine_and_compute_union(x, y, out); break;
    case Op::subtract: ok = PMP::corefine_and_compute_difference(x, y, out); break;
    case Op::intersect: ok = PMP::corefine_and_compute_intersection(x, y, out); break;
  }
  if (!ok)
    throw Error(ErrorCode::resource_limit,
                "corefinement cannot represent the Boolean result as a manifold mesh (e.g. solids touching "
                "along an edge); the answer is undecided");
  return from_sm(out);
}

}  // namespace

Mesh mesh_union(const Mesh& a, const Mesh& b) { return boolean(a, b, Op::unite); }
Mesh mesh_difference(const Mesh& a, const Mesh& b) { return boolean(a, b, Op::subtract); }
Mesh mesh_intersection(const Mesh& a, const Mesh& b) { return boolean(a, b, Op::intersect); }

Mesh convex_hull(const Mesh& m) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  std::vector<K::Point_3> pts;
  std::vector<char> used(m.vertices.size(), 0);
  for (const auto& f : m.faces)
    for (auto v : f) used[v] = 1;
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    if (used[i]) pts.push_back(to_cgal(m.vertices[i]));
  SM hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  return from_sm(hull);
}

ProxyReport proxy_check(const Mesh& mesh, const std::vector<Mesh>& pieces) {
  if (pieces.empty()) throw Error(ErrorCode::invalid_argument, "proxy-check needs at least one piece");
  require_valid_solid(mesh, -1);
  for (std::size_t i = 0; i < pieces.size(); ++i) require_valid_solid(pieces[i], static_cast<long>(i));
  ProxyReport r;
  r.mesh_volume = mesh_volume(mesh);
  r.all_convex = true;
  for (const Mesh& p : pieces) {
    ProxyPieceReport pr;
    pr.volume = mesh_volume(p);
    pr.hull_volume = mesh_volume(convex_hull(p));
    pr.convex = pr.hull_volume == pr.volume;
    r.all_convex = r.all_convex && pr.convex;
    r.pieces.push_back(pr);
  }
  // Issue #14 item 8: union volumes by the corefinement patch sums (no Boolean result mesh, so
  // nothing needs to be a manifold: U = conv M touching M, pieces touching along an edge):
  // vol(M \ U) = vol(M ∪ U) − vol U and vol(U \ M) = vol(M ∪ U) − vol M.
  r.union_volume = detail3d::union_volume(pieces);
  std::vector<Mesh> all = pieces;
  all.push_back(mesh);
  const Rational with_mesh = detail3d::union_volume(all);
  r.missed_volume = with_mesh - r.union_volume;
  r.false_volume = with_mesh - r.mesh_volume;
  r.verdict = sgn(r.missed_volume) > 0 || !r.all_convex ? ProxyVerdict::unsafe
              : sgn(r.false_volume) > 0                  ? ProxyVerdict::conservative
                                                         : ProxyVerdict::exact;
  return r;
}

const char* to_string(ProxyVerdict v) {
  switch (v) {
    case ProxyVerdict::exact: return "exact";
    case ProxyVerdict::conservative: return "conservative";
    case ProxyVerdict::unsafe: return "unsafe";
  }
  return "?";
}

}  // namespace packoracle
