// Exact cell classification of a segment arrangement (§1.4): the slow-but-complete way to turn a
// set described by a membership test into a closed Region that keeps its segments and points.
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "packoracle/arrangement.hpp"
#include "packoracle/error.hpp"
#include "packoracle/predicates.hpp"
#include "src/geom2d/cgal_convert.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

namespace {
using Traits = CGAL::Arr_segment_traits_2<cgal::Kernel>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Vertex = Arrangement::Vertex_const_handle;
using Halfedge = Arrangement::Halfedge_const_handle;
using Face = Arrangement::Face_const_handle;

Point2 midpoint(const Point2& a, const Point2& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }

// A point strictly inside bounded face f, without point location (CGAL's landmark locator overflowed
// the stack on large NFP arrangements): nudge from the midpoint m of an outer-boundary halfedge to
// its left (the face's side); p = m + k·n lies in f iff the segment (m, p] meets no boundary edge of
// f and no isolated vertex of f — every other cell is separated from f by f's own boundary.
Point2 face_sample(Face f) {
  std::vector<Segment2> boundary;
  std::vector<Point2> lone;
  auto collect = [&](Arrangement::Ccb_halfedge_const_circulator c) {
    auto start = c;
    do boundary.push_back({cgal::from_cgal(c->source()->point()), cgal::from_cgal(c->target()->point())});
    while (++c != start);
  };
  collect(f->outer_ccb());
  for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) collect(*h);
  for (auto v = f->isolated_vertices_begin(); v != f->isolated_vertices_end(); ++v) lone.push_back(cgal::from_cgal(v->point()));
  // Only the starting edge (or its twin, on an antenna) passes through m, an edge midpoint.
  Arrangement::Ccb_halfedge_const_circulator start = f->outer_ccb(), c = start;
  do {
    const Point2 s = cgal::from_cgal(c->source()->point()), t = cgal::from_cgal(c->target()->point());
    const Point2 m = midpoint(s, t);
    const Rational nx = -(t.y - s.y), ny = t.x - s.x;
    Rational k(1, 2);
    for (int i = 0; i < 200; ++i, k /= 2) {
      const Point2 p{m.x + k * nx, m.y + k * ny};
      bool clear = true;
      for (const Segment2& e : boundary)
        if (!on_segment(m, e.a, e.b) && segments_intersect(m, p, e.a, e.b)) {
          clear = false;
          break;
        }
      for (const Point2& v : lone)
        if (clear && on_segment(v, m, p)) clear = false;
      if (clear) return p;
    }
  } while (++c != start);
  throw Error(ErrorCode::internal, "classify_arrangement: no sample point found for a face");
}

}  // namespace

void append_boundary_segments(const Polygon& p, std::vector<Segment2>& out) {
  auto add = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) out.push_back({r[i], r[(i + 1) % r.size()]});
  };
  add(p.outer);
  for (const Ring& h : p.holes) add(h);
}

Region classify_arrangement(const std::vector<Segment2>& segments, const std::function<bool(const Point2&)>& member,
                            ArrangementStats* stats) {
  limits::NoRefusalScope no_refusal;  // CGAL is not exception-safe (resource_limits.hpp)
  Arrangement arr;
  std::vector<Traits::X_monotone_curve_2> curves;
  std::vector<cgal::Point> isolated;
  for (const Segment2& s : segments) {
    if (s.a == s.b) isolated.push_back(cgal::to_cgal(s.a));
    else curves.emplace_back(cgal::to_cgal(s.a), cgal::to_cgal(s.b));
  }
  CGAL::insert(arr, curves.begin(), curves.end());
  for (const auto& p : isolated) CGAL::insert_point(arr, p);

  ArrangementStats st;
  st.vertices = arr.number_of_vertices();
  st.edges = arr.number_of_edges();
  st.faces = arr.number_of_faces();

  auto call = [&](const Point2& p) {
    ++st.member_calls;
    return member(p);
  };

  // --- classify every cell -----------------------------------------------------------------------
  std::map<const void*, bool> face_in, edge_in, vertex_in;  // keyed by the handle's address
  auto key = [](auto h) { return static_cast<const void*>(&*h); };
  // unbounded face: a point beyond every segment
  for (Face f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    bool in;
    if (f->is_unbounded()) {
      Point2 far{0, 0};
      if (arr.number_of_vertices() > 0) {
        Rational mx = cgal::to_rational(arr.vertices_begin()->point().x()), my = cgal::to_rational(arr.vertices_begin()->point().y());
        for (Vertex v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
          const Rational x = cgal::to_rational(v->point().x()), y = cgal::to_rational(v->point().y());
          if (x > mx) mx = x;
          if (y > my) my = y;
        }
        far = {mx + 1, my + 1};
      }
      in = call(far);
    } else {
      in = call(face_sample(f));
    }
    face_in[key(f)] = in;
  }
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const Point2 s = cgal::from_cgal(e->source()->point()), t = cgal::from_cgal(e->target()->point());
    edge_in[key(Halfedge(e))] = call(midpoint(s, t));
  }
  for (Vertex v = arr.vertices_begin(); v != arr.vertices_end(); ++v) vertex_in[key(v)] = call(cgal::from_cgal(v->point()));

  auto edge_member = [&](Halfedge h) {
    auto it = edge_in.find(key(h));
    if (it == edge_in.end()) it = edge_in.find(key(h->twin()));
    return it->second;
  };
  auto face_member = [&](Face f) { return face_in.at(key(f)); };

  // --- closedness check: the boundary of a member cell is member -------------------------------------
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    Halfedge h = e;
    const bool touches_member_face = face_member(h->face()) || face_member(h->twin()->face());
    if (touches_member_face && !edge_member(h))
      throw Error(ErrorCode::internal, "classify_arrangement: set is not closed (edge next to a member face)");
    if ((touches_member_face || edge_member(h)) &&
        (!vertex_in.at(key(h->source())) || !vertex_in.at(key(h->target()))))
      throw Error(ErrorCode::internal, "classify_arrangement: set is not closed (vertex next to a member edge)");
  }

  Region out;
  // --- faces: components of member faces connected through shared edges ---------------------------
  std::vector<Face> faces;
  std::map<const void*, size_t> face_index;
  for (Face f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (face_member(f)) {
      if (f->is_unbounded()) throw Error(ErrorCode::internal, "classify_arrangement: unbounded member set");
      face_index[key(f)] = faces.size();
      faces.push_back(f);
    }
  std::vector<size_t> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<size_t(size_t)> find = [&](size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    Face a = e->face(), b = e->twin()->face();
    if (a != b && face_member(a) && face_member(b)) parent[find(face_index[key(a)])] = find(face_index[key(b)]);
  }
  // boundary halfedges: member face on the left, non-member on the right
  auto is_boundary = [&](Halfedge h) { return face_member(h->face()) && !face_member(h->twin()->face()); };
  std::map<const void*, bool> used;
  std::map<size_t, Ring> outer_of;
  std::map<size_t, std::vector<Ring>> holes_of;
  for (auto hit = arr.halfedges_begin(); hit != arr.halfedges_end(); ++hit) {
    Halfedge h = hit;
    if (!is_boundary(h) || used[key(h)]) continue;
    Ring ring;
    Halfedge c = h;
    do {
      used[key(c)] = true;
      ring.push_back(cgal::from_cgal(c->source()->point()));
      Halfedge n = c->next();
      while (!is_boundary(n)) n = n->twin()->next();
      c = n;
    } while (c != h);
    const size_t comp = find(face_index[key(h->face())]);
    if (sgn(twice_signed_area(ring)) > 0) {
      if (outer_of.count(comp)) throw Error(ErrorCode::internal, "classify_arrangement: two outer rings in one component");
      outer_of[comp] = std::move(ring);
    } else {
      holes_of[comp].push_back(std::move(ring));
    }
  }
  for (auto& [comp, outer] : outer_of) {
    Polygon p;
    p.outer = std::move(outer);
    p.holes = std::move(holes_of[comp]);
    out.faces.push_back(std::move(p));
  }
  // --- isolated member edges and points -------------------------------------------------------------
  std::vector<Segment2> lone_edges;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    Halfedge h = e;
    if (edge_member(h) && !face_member(h->face()) && !face_member(h->twin()->face()))
      lone_edges.push_back({cgal::from_cgal(h->source()->point()), cgal::from_cgal(h->target()->point())});
  }
  out.edges = merge_collinear(std::move(lone_edges));
  for (Vertex v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    if (!vertex_in.at(key(v))) continue;
    bool has_member_edge = false;
    if (!v->is_isolated()) {
      auto c = v->incident_halfedges(), start = c;
      do {
        if (edge_member(c)) has_member_edge = true;
      } while (++c != start && !has_member_edge);
    } else if (face_member(v->face())) {
      has_member_edge = true;  // an isolated vertex inside a member face is part of the face
    }
    if (!has_member_edge) out.points.push_back(cgal::from_cgal(v->point()));
  }
  canonicalize(out);
  if (stats) *stats = st;
  return out;
}

}  // namespace packoracle
