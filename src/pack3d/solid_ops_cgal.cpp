// The only CGAL TU of src/pack3d (issue #4): exact point-in-solid, surface intersection and the
// exact volume + witness of A ∩ B by corefinement over Epeck (FT = mpq_class with GMPXX).
// docs/certify3d.md §pairs explains why the patch classification below gives vol(A ∩ B) exactly.
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <array>
#include <vector>

#include "packoracle/error.hpp"
#include "src/geom3d/cgal_convert3.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle::detail3d {
namespace {

using cgal3::K;
using cgal3::P3;
using cgal3::SM;
using cgal3::to_cgal;
using cgal3::to_sm;
using VI = SM::Vertex_index;
using FI = SM::Face_index;
using EI = SM::Edge_index;
namespace PMP = CGAL::Polygon_mesh_processing;
using Side = CGAL::Side_of_triangle_mesh<SM, K>;

using Exact3 = std::array<Rational, 3>;

Exact3 exact_of(const P3& p) { return {CGAL::exact(p.x()), CGAL::exact(p.y()), CGAL::exact(p.z())}; }

std::array<VI, 3> face_vertices(const SM& sm, FI f) {
  auto h = sm.halfedge(f);
  return {sm.target(h), sm.target(sm.next(h)), sm.target(sm.next(sm.next(h)))};
}

// det(a, b, c) = 6 × signed volume of the tetrahedron (0, a, b, c).
Rational det3(const Exact3& a, const Exact3& b, const Exact3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

struct Patches {
  std::vector<int> patch_of;  // per face index
  std::vector<FI> representative;
};

// Faces joined across edges that are not on the intersection curve (ecm = false).
Patches patches(const SM& sm, const SM::Property_map<EI, bool>& ecm) {
  Patches p;
  p.patch_of.assign(sm.number_of_faces() + sm.number_of_removed_faces(), -1);
  std::vector<FI> stack;
  for (FI f : sm.faces()) {
    if (p.patch_of[f] != -1) continue;
    const int id = static_cast<int>(p.representative.size());
    p.representative.push_back(f);
    p.patch_of[f] = id;
    stack.push_back(f);
    while (!stack.empty()) {
      FI g = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(sm.halfedge(g), sm)) {
        if (ecm[sm.edge(h)]) continue;
        FI n = sm.face(sm.opposite(h));
        if (n == SM::null_face() || p.patch_of[n] != -1) continue;
        p.patch_of[n] = id;
        stack.push_back(n);
      }
    }
  }
  return p;
}

P3 centroid_of(const SM& sm, FI f) {
  auto v = face_vertices(sm, f);
  return CGAL::centroid(sm.point(v[0]), sm.point(v[1]), sm.point(v[2]));
}

K::Vector_3 normal_of(const SM& sm, FI f) {
  auto v = face_vertices(sm, f);
  return CGAL::cross_product(sm.point(v[1]) - sm.point(v[0]), sm.point(v[2]) - sm.point(v[0]));
}

// For a face fa of `a` lying on the surface of `b` (its centroid c is on ∂b): +1 if the face of b
// through c that is coplanar with fa has the same orientation, −1 if opposite (exact).
int coplanar_orientation(const SM& a, FI fa, const P3& c, const SM& b, const std::vector<CGAL::Bbox_3>& bboxes) {
  auto va = face_vertices(a, fa);
  const CGAL::Bbox_3 cb = c.bbox();
  const K::Vector_3 na = normal_of(a, fa);
  for (FI fb : b.faces()) {
    if (!CGAL::do_overlap(bboxes[fb], cb)) continue;
    auto vb = face_vertices(b, fb);
    const P3 &p = b.point(vb[0]), &q = b.point(vb[1]), &r = b.point(vb[2]);
    if (!K::Triangle_3(p, q, r).has_on(c)) continue;
    if (CGAL::orientation(p, q, r, a.point(va[0])) != CGAL::COPLANAR ||
        CGAL::orientation(p, q, r, a.point(va[1])) != CGAL::COPLANAR ||
        CGAL::orientation(p, q, r, a.point(va[2])) != CGAL::COPLANAR)
      continue;
    return CGAL::sign(na * normal_of(b, fb)) == CGAL::POSITIVE ? 1 : -1;
  }
  throw Error(ErrorCode::internal, "corefinement: a boundary patch has no coplanar partner face");
}

// Issue #14 item 7: an exact witness strictly inside A ∩ B, constructed without iteration.
// f is a face of ∂(A ∩ B) (outward normal n): its centroid c lies on no other surface face, and
// c − εn is inside both solids for small ε > 0. Let t* be the smallest t > 0 at which the ray
// c − t·n meets any face of A or B (exact Epeck intersections); the open segment (0, t*) crosses
// neither surface, so c − (t*/2)·n is strictly inside both. nullopt only for a degenerate face.
std::optional<Point3> witness_from(const SM& sm, FI f, const SM& A, const SM& B) {
  auto v = face_vertices(sm, f);
  const P3 c = CGAL::centroid(sm.point(v[0]), sm.point(v[1]), sm.point(v[2]));
  const K::Vector_3 n = normal_of(sm, f);
  if (n == CGAL::NULL_VECTOR) return std::nullopt;
  const K::Ray_3 ray(c, -n);
  const K::FT nn = n.squared_length();
  std::optional<K::FT> best;
  auto consider = [&](const P3& p) {
    const K::FT t = ((c - p) * n) / nn;  // p = c − t·n
    if (CGAL::sign(t) > 0 && (!best || t < *best)) best = t;
  };
  for (const SM* m : {&A, &B})
    for (FI g : m->faces()) {
      if (m == &sm && g == f) continue;
      auto w = face_vertices(*m, g);
      const K::Triangle_3 tri(m->point(w[0]), m->point(w[1]), m->point(w[2]));
      if (tri.is_degenerate() || !CGAL::do_intersect(ray, tri)) continue;
      const auto x = CGAL::intersection(ray, tri);
      if (!x) continue;
      if (const P3* p = boost::get<P3>(&*x)) consider(*p);
      else if (const K::Segment_3* s = boost::get<K::Segment_3>(&*x)) consider(s->source()), consider(s->target());
    }
  if (!best) return std::nullopt;
  const P3 q = c - (*best / 2) * n;
  return Point3{CGAL::exact(q.x()), CGAL::exact(q.y()), CGAL::exact(q.z())};
}

Rational signed_volume(const SM& sm) {
  Rational v = 0;
  for (FI f : sm.faces()) {
    auto fv = face_vertices(sm, f);
    v += det3(exact_of(sm.point(fv[0])), exact_of(sm.point(fv[1])), exact_of(sm.point(fv[2])));
  }
  return v / 6;
}

}  // namespace

struct ExactSolid::Impl {
  SM sm;
  std::unique_ptr<Side> side;
};

ExactSolid::ExactSolid(const Mesh& m) : impl_(std::make_unique<Impl>()) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  impl_->sm = to_sm(m);
  impl_->side = std::make_unique<Side>(impl_->sm);
}
ExactSolid::~ExactSolid() = default;
ExactSolid::ExactSolid(ExactSolid&&) noexcept = default;
ExactSolid& ExactSolid::operator=(ExactSolid&&) noexcept = default;

int ExactSolid::side(const Point3& p) const {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  switch ((*impl_->side)(to_cgal(p))) {
    case CGAL::ON_BOUNDED_SIDE: return 1;
    case CGAL::ON_BOUNDARY: return 0;
    default: return -1;
  }
}

bool surfaces_intersect(const Mesh& a, const Mesh& b) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  SM A = to_sm(a), B = to_sm(b);
  return PMP::do_intersect(A, B);
}

SolidIntersection intersect_solids(const Mesh& a, const Mesh& b, bool want_witness) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  SolidIntersection r;
  SM A = to_sm(a), B = to_sm(b);
  auto ecm_a = A.add_property_map<EI, bool>("e:constrained", false).first;
  auto ecm_b = B.add_property_map<EI, bool>("e:constrained", false).first;
  r.surfaces_meet = PMP::do_intersect(A, B);
  if (r.surfaces_meet) {
    try {
      PMP::corefine(A, B, CGAL::parameters::edge_is_constrained_map(ecm_a),
                    CGAL::parameters::edge_is_constrained_map(ecm_b));
    } catch (const std::exception& e) {
      throw Error(ErrorCode::internal, std::string("corefinement failed: ") + e.what());
    }
  }
  // Issue #14 item 2: without corefinement no edge is constrained, so each patch is a whole
  // shell; every shell (cavity, second component) is classified on its own, at a face centroid
  // (a point of that shell's surface, never an unused vertex).
  Side in_a(A), in_b(B);
  std::vector<CGAL::Bbox_3> bb_b(B.number_of_faces() + B.number_of_removed_faces());
  for (FI f : B.faces()) {
    auto v = face_vertices(B, f);
    bb_b[f] = B.point(v[0]).bbox() + B.point(v[1]).bbox() + B.point(v[2]).bbox();
  }
  // Each patch lies entirely inside, outside or on the other surface: classify its representative.
  const Patches pa = patches(A, ecm_a), pb = patches(B, ecm_b);
  std::vector<char> take_a(pa.representative.size(), 0), take_b(pb.representative.size(), 0);
  for (std::size_t i = 0; i < pa.representative.size(); ++i) {
    const FI f = pa.representative[i];
    const P3 c = centroid_of(A, f);
    const auto s = in_b(c);
    if (s == CGAL::ON_BOUNDED_SIDE) take_a[i] = 1;
    else if (s == CGAL::ON_BOUNDARY) take_a[i] = coplanar_orientation(A, f, c, B, bb_b) > 0 ? 1 : 0;
  }
  for (std::size_t i = 0; i < pb.representative.size(); ++i) {
    const P3 c = centroid_of(B, pb.representative[i]);
    take_b[i] = in_a(c) == CGAL::ON_BOUNDED_SIDE ? 1 : 0;  // coplanar faces are counted from A only
  }
  // vol(A ∩ B) = Σ signed tetrahedra over the taken faces (= the faces of ∂(A ∩ B)).
  Rational v6 = 0;
  std::vector<std::pair<const SM*, FI>> boundary;  // faces of ∂(A ∩ B), for the witness
  for (FI f : A.faces()) {
    if (!take_a[pa.patch_of[f]]) continue;
    auto fv = face_vertices(A, f);
    v6 += det3(exact_of(A.point(fv[0])), exact_of(A.point(fv[1])), exact_of(A.point(fv[2])));
    boundary.push_back({&A, f});
  }
  for (FI f : B.faces()) {
    if (!take_b[pb.patch_of[f]]) continue;
    auto fv = face_vertices(B, f);
    v6 += det3(exact_of(B.point(fv[0])), exact_of(B.point(fv[1])), exact_of(B.point(fv[2])));
    boundary.push_back({&B, f});
  }
  r.volume = v6 / 6;
  if (want_witness && sgn(r.volume) > 0) {
    for (const auto& [sm, f] : boundary) {
      r.witness = witness_from(*sm, f, A, B);  // the first non-degenerate face always gives one
      if (r.witness) break;
    }
    if (!r.witness) throw Error(ErrorCode::internal, "positive intersection volume without a boundary face");
    const P3 w = to_cgal(*r.witness);
    if (in_a(w) != CGAL::ON_BOUNDED_SIDE || in_b(w) != CGAL::ON_BOUNDED_SIDE)
      throw Error(ErrorCode::internal, "constructed witness is not strictly inside both solids");
  }
  return r;
}

Rational union_volume(const std::vector<Mesh>& solids) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  const std::size_t k = solids.size();
  std::vector<SM> S;
  S.reserve(k);
  for (const Mesh& m : solids) S.push_back(to_sm(m));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      if (!PMP::do_intersect(S[i], S[j])) continue;
      try {
        PMP::corefine(S[i], S[j]);
      } catch (const std::exception& e) {
        throw Error(ErrorCode::internal, std::string("corefinement failed: ") + e.what());
      }
    }
  std::vector<std::unique_ptr<Side>> side;
  std::vector<std::vector<CGAL::Bbox_3>> bbox(k);
  for (std::size_t j = 0; j < k; ++j) {
    side.push_back(std::make_unique<Side>(S[j]));
    bbox[j].resize(S[j].number_of_faces() + S[j].number_of_removed_faces());
    for (FI f : S[j].faces()) {
      auto v = face_vertices(S[j], f);
      bbox[j][f] = S[j].point(v[0]).bbox() + S[j].point(v[1]).bbox() + S[j].point(v[2]).bbox();
    }
  }
  Rational v6 = 0;
  for (std::size_t i = 0; i < k; ++i)
    for (FI f : S[i].faces()) {
      const P3 c = centroid_of(S[i], f);
      bool take = true;
      for (std::size_t j = 0; j < k && take; ++j) {
        if (j == i) continue;
        const auto s = (*side[j])(c);
        if (s == CGAL::ON_BOUNDED_SIDE) take = false;
        else if (s == CGAL::ON_BOUNDARY) take = j > i && coplanar_orientation(S[i], f, c, S[j], bbox[j]) > 0;
      }
      if (!take) continue;
      auto fv = face_vertices(S[i], f);
      v6 += det3(exact_of(S[i].point(fv[0])), exact_of(S[i].point(fv[1])), exact_of(S[i].point(fv[2])));
    }
  return v6 / 6;
}

std::optional<Rational> intersection_volume_boolean(const Mesh& a, const Mesh& b) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  SM A = to_sm(a), B = to_sm(b), out;
  if (!PMP::corefine_and_compute_intersection(A, B, out)) return std::nullopt;
  return signed_volume(out);
}

}  // namespace packoracle::detail3d
