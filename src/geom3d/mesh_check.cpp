// Mesh validity and exact mass properties (§2, issue #4): edge incidences, vertex links,
// orientation, components, Euler characteristic / genus, degenerate faces, unused vertices,
// exact signed volume Σ det(a,b,c)/6, exact centre of mass, exact bbox. The exact
// self-intersection pass is in selfx_cgal.cpp.
#include "packoracle/mesh_check.hpp"
#include "packoracle/resource_limits.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace packoracle {
namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index is the root: deterministic
  }
};

// det(a, b, c) = a · (b × c): six times the signed volume of the tetrahedron (0, a, b, c).
Rational det3(const Point3& a, const Point3& b, const Point3& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

bool has_repeated_index(const std::array<std::uint32_t, 3>& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }

bool collinear(const Point3& a, const Point3& b, const Point3& c) {
  const Rational ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const Rational vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  return uy * vz == uz * vy && uz * vx == ux * vz && ux * vy == uy * vx;
}

std::string edge_text(long a, long b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

void check_indices(const Mesh& m) {
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (auto v : m.faces[f])
      if (v >= m.vertices.size())
        throw Error(ErrorCode::mesh_syntax,
                    "face " + std::to_string(f) + " references vertex " + std::to_string(v) + " of " +
                        std::to_string(m.vertices.size()),
                    static_cast<long>(f), static_cast<long>(v));
}


// Exact parity of crossings of a ray from p with the faces of component `c` (p not on them).
// Directions come from a fixed sequence; a direction whose line meets an edge, a vertex or lies in
// a face plane is rejected exactly and the next one is tried (deterministic).
bool point_inside_component(const Mesh& m, const std::vector<long>& comp_id, long c, const Point3& p) {
  auto orient = [](const Point3& a, const Point3& b, const Point3& cc, const Point3& d) {
    return sgn(det3({a.x - d.x, a.y - d.y, a.z - d.z}, {b.x - d.x, b.y - d.y, b.z - d.z},
                    {cc.x - d.x, cc.y - d.y, cc.z - d.z}));
  };
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (int attempt = 0; attempt < 64; ++attempt) {
    limits::checkpoint();  // issue #13: per-input budget
    auto next = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<long>((state >> 33) % 2001) - 1000;
    };
    const Point3 q{p.x + next(), p.y + next(), p.z + Rational(next()) / 7 + Rational(1) / 3};
    bool degenerate = false;
    long crossings = 0;
    for (const auto& f : m.faces) {
      if (comp_id[f[0]] != c) continue;
      const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &cc = m.vertices[f[2]];
      const int s1 = orient(p, q, a, b), s2 = orient(p, q, b, cc), s3 = orient(p, q, cc, a);
      const bool pos = s1 >= 0 && s2 >= 0 && s3 >= 0, neg = s1 <= 0 && s2 <= 0 && s3 <= 0;
      if (!pos && !neg) continue;  // the line misses the closed triangle
      if (s1 == 0 || s2 == 0 || s3 == 0) {
        // the line meets an edge or a vertex, or lies in the plane: try another direction
        degenerate = true;
        break;
      }
      // the line crosses the triangle's interior at p + t·(q − p), f affine: f(p + t(q−p)) =
      // f(p) + t (f(q) − f(p)) vanishes at some t > 0 iff f(p) and f(q) − f(p) have opposite signs
      const Rational fp = det3({a.x - p.x, a.y - p.y, a.z - p.z}, {b.x - p.x, b.y - p.y, b.z - p.z},
                               {cc.x - p.x, cc.y - p.y, cc.z - p.z});
      const Rational fq = det3({a.x - q.x, a.y - q.y, a.z - q.z}, {b.x - q.x, b.y - q.y, b.z - q.z},
                               {cc.x - q.x, cc.y - q.y, cc.z - q.z});
      if (sgn(fp) == 0) {
        degenerate = true;  // p on the plane (cannot happen for disjoint shells); retry
        break;
      }
      if (sgn(fq - fp) != 0 && sgn(fq - fp) != sgn(fp)) ++crossings;
    }
    if (!degenerate) return crossings % 2 == 1;
  }
  throw Error(ErrorCode::resource_limit, "point-in-shell test: no non-degenerate ray direction found");
}

}  // namespace

Rational mesh_volume(const Mesh& m) {
  check_indices(m);
  Rational s = 0;
  for (const auto& f : m.faces) s += det3(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
  return s / 6;
}

Point3 center_of_mass(const Mesh& m) {
  check_indices(m);
  // COM = Σ det_f (a+b+c) / (24 V), tetrahedra (0,a,b,c) of volume det_f/6 and centroid (a+b+c)/4
  Rational s = 0, sx = 0, sy = 0, sz = 0;
  for (const auto& f : m.faces) {
    const Point3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const Rational d = det3(a, b, c);
    s += d;
    sx += d * (a.x + b.x + c.x);
    sy += d * (a.y + b.y + c.y);
    sz += d * (a.z + b.z + c.z);
  }
  if (sgn(s) == 0) throw Error(ErrorCode::invalid_argument, "centre of mass of a mesh with zero volume");
  const Rational q = 4 * s;  // 24 V = 4 Σ det
  return {sx / q, sy / q, sz / q};
}

Box3 bounding_box(const Mesh& m) {
  check_indices(m);
  std::vector<char> used(m.vertices.size(), m.faces.empty() ? 1 : 0);
  for (const auto& f : m.faces)
    for (auto v : f) used[v] = 1;
  Box3 b{{0, 0, 0}, {0, 0, 0}};
  bool first = true;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    if (!used[i]) continue;
    const Point3& p = m.vertices[i];
    if (first) {
      b.min = b.max = p;
      first = false;
      continue;
    }
    if (p.x < b.min.x) b.min.x = p.x;
    if (p.y < b.min.y) b.min.y = p.y;
    if (p.z < b.min.z) b.min.z = p.z;
    if (p.x > b.max.x) b.max.x = p.x;
    if (p.y > b.max.y) b.max.y = p.y;
    if (p.z > b.max.z) b.max.z = p.z;
  }
  return b;
}

MeshReport check_mesh(const Mesh& m, const MeshCheckOptions& opt) {
  check_indices(m);
  MeshReport r;
  const std::size_t nv = m.vertices.size(), nf = m.faces.size();
  r.vertices = nv;
  r.faces = nf;
  auto list = [&](auto& v, auto x) {
    if (v.size() < opt.max_listed) v.push_back(x);
  };

  // degenerate faces (exact) and used vertices
  std::vector<char> used(nv, 0), degenerate(nf, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = m.faces[f];
    for (auto v : t) used[v] = 1;
    if (has_repeated_index(t) || collinear(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]])) {
      degenerate[f] = 1;
      ++r.degenerate_faces;
      list(r.first_degenerate_faces, static_cast<long>(f));
    }
  }
  for (std::size_t v = 0; v < nv; ++v) {
    if (used[v]) ++r.used_vertices;
    else {
      ++r.unused_vertices;
      list(r.first_unused_vertices, static_cast<long>(v));
    }
  }

  // edge incidences: (min, max, face, corner k, forward?) for faces without a repeated index
  struct Half {
    std::uint32_t a, b;  // a < b
    std::uint32_t face;
    std::uint8_t k;      // edge from corner k to corner k+1
    bool forward;        // traversed a -> b
  };
  std::vector<Half> hs;
  hs.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    limits::checkpoint();  // issue #13: per-input budget
    const auto& t = m.faces[f];
    if (has_repeated_index(t)) continue;
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], w = t[(k + 1) % 3];
      hs.push_back({std::min(u, w), std::max(u, w), static_cast<std::uint32_t>(f), k, u < w});
    }
  }
  std::sort(hs.begin(), hs.end(), [](const Half& x, const Half& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.face < y.face;
  });
  UnionFind corners(3 * nf);  // vertex links: corner (f, k) = 3f + k
  auto corner_of = [&](std::uint32_t f, std::uint32_t v) {
    const auto& t = m.faces[f];
    return 3 * static_cast<std::size_t>(f) + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
  };
  std::optional<Error> open_err, nm_err, orient_err;
  for (std::size_t i = 0; i < hs.size();) {
    std::size_t j = i;
    while (j < hs.size() && hs[j].a == hs[i].a && hs[j].b == hs[i].b) ++j;
    const std::size_t n = j - i;
    ++r.edges;
    const long a = hs[i].a, b = hs[i].b;
    if (n == 1) {
      ++r.boundary_edges;
      list(r.first_boundary_edges, std::make_pair(a, b));
      if (!open_err)
        open_err = Error(ErrorCode::mesh_open,
                         "boundary edge " + edge_text(a, b) + " has only face " + std::to_string(hs[i].face),
                         static_cast<long>(hs[i].face), a);
    } else if (n > 2) {
      ++r.nonmanifold_edges;
      list(r.first_nonmanifold_edges, std::make_pair(a, b));
      if (!nm_err) {
        std::string fs;
        for (std::size_t k = i; k < j; ++k) fs += (k > i ? ", " : "") + std::to_string(hs[k].face);
        nm_err = Error(ErrorCode::mesh_non_manifold,
                       "edge " + edge_text(a, b) + " has " + std::to_string(n) + " faces (" + fs + ")",
                       static_cast<long>(hs[i].face), a);
      }
    } else {
      const Half &x = hs[i], &y = hs[i + 1];
      if (x.forward == y.forward) {
        ++r.orientation_conflicts;
        list(r.first_conflict_edges, std::make_pair(a, b));
        if (!orient_err)
          orient_err = Error(ErrorCode::mesh_inconsistent_orientation,
                             "faces " + std::to_string(x.face) + " and " + std::to_string(y.face) +
                                 " traverse edge " + edge_text(a, b) + " in the same direction",
                             static_cast<long>(x.face), a);
      }
      corners.unite(corner_of(x.face, x.a), corner_of(y.face, y.a));
      corners.unite(corner_of(x.face, x.b), corner_of(y.face, y.b));
    }
    i = j;
  }
  // vertex links: the corners at v must form one fan
  {
    std::vector<std::size_t> root(nv, SIZE_MAX);
    std::vector<char> bad(nv, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (has_repeated_index(m.faces[f])) continue;
      for (std::size_t k = 0; k < 3; ++k) {
        const auto v = m.faces[f][k];
        const std::size_t c = corners.find(3 * f + k);
        if (root[v] == SIZE_MAX) root[v] = c;
        else if (root[v] != c) bad[v] = 1;
      }
    }
    for (std::size_t v = 0; v < nv; ++v)
      if (bad[v]) {
        ++r.nonmanifold_vertices;
        list(r.first_nonmanifold_vertices, static_cast<long>(v));
        if (!nm_err)
          nm_err = Error(ErrorCode::mesh_non_manifold,
                         "the faces around vertex " + std::to_string(v) + " form more than one fan", std::nullopt,
                         static_cast<long>(v));
      }
  }
  r.closed = nf > 0 && r.boundary_edges == 0;
  r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0;
  r.oriented = r.manifold && r.orientation_conflicts == 0;

  // components (faces joined through shared vertices), Euler characteristic, volumes
  UnionFind comp(nv);
  for (const auto& t : m.faces) {
    comp.unite(t[0], t[1]);
    comp.unite(t[1], t[2]);
  }
  std::vector<long> comp_id(nv, -1);
  long nc = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (used[v]) {
      const std::size_t root = comp.find(v);
      if (comp_id[root] < 0) comp_id[root] = nc++;
      comp_id[v] = comp_id[root];
    }
  r.components = nc;
  std::vector<long> cv(nc, 0), ce(nc, 0), cf(nc, 0), first_face(nc, -1);
  for (std::size_t v = 0; v < nv; ++v)
    if (used[v]) ++cv[comp_id[v]];
  for (std::size_t i = 0; i < hs.size();) {
    std::size_t j = i;
    while (j < hs.size() && hs[j].a == hs[i].a && hs[j].b == hs[i].b) ++j;
    ++ce[comp_id[hs[i].a]];
    i = j;
  }
  std::vector<Rational> det_sum(nc, 0);
  Rational s = 0, sx = 0, sy = 0, sz = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    limits::checkpoint();  // issue #13: per-input budget
    const auto& t = m.faces[f];
    const long c = comp_id[t[0]];
    if (!has_repeated_index(t)) ++cf[c];
    if (first_face[c] < 0) first_face[c] = static_cast<long>(f);
    const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &cc = m.vertices[t[2]];
    const Rational d = det3(a, b, cc);
    det_sum[c] += d;
    s += d;
    sx += d * (a.x + b.x + cc.x);
    sy += d * (a.y + b.y + cc.y);
    sz += d * (a.z + b.z + cc.z);
  }
  r.volume = s / 6;
  for (long c = 0; c < nc; ++c) r.component_volumes.push_back(det_sum[c] / 6);
  if (sgn(s) != 0) r.center_of_mass = {sx / (4 * s), sy / (4 * s), sz / (4 * s)};
  const long proper_faces = std::count_if(m.faces.begin(), m.faces.end(), [](const auto& t) { return !has_repeated_index(t); });
  r.euler_characteristic = static_cast<long>(r.used_vertices) - static_cast<long>(r.edges) + proper_faces;
  if (r.closed && r.manifold && r.oriented) {
    long g = 0;
    for (long c = 0; c < nc; ++c) g += (2 - (cv[c] - ce[c] + cf[c])) / 2;
    r.genus = g;
  }
  r.bbox = bounding_box(m);

  std::optional<Error> selfx_err;
  if (opt.self_intersections) {
    r.self_intersections_checked = true;
    const auto pairs = self_intersecting_pairs(m);
    r.self_intersections = static_cast<long>(pairs.size());
    for (const auto& [f, g] : pairs) {
      const auto &a = m.faces[f], &b = m.faces[g];
      int shared = 0;
      for (auto u : a)
        for (auto w : b) shared += u == w;
      if (shared == 0) ++r.self_intersections_nonadjacent;
      list(r.first_self_intersecting_pairs, std::make_pair(f, g));
    }
    if (!pairs.empty())
      selfx_err = Error(ErrorCode::mesh_self_intersection,
                        "faces " + std::to_string(pairs[0].first) + " and " + std::to_string(pairs[0].second) +
                            " intersect (" + std::to_string(pairs.size()) + " intersecting face pairs)",
                        pairs[0].first);
  }

  // outward: shell c at nesting depth k (number of other shells containing it) must have
  // sign(vol_c) = (−1)^k, i.e. outer shells positive, cavities negative: winding numbers 0/1.
  std::optional<Error> inward_err;
  r.outward = r.closed && r.oriented && nc > 0 && !selfx_err;
  if (r.outward) {
    std::vector<long> rep(nc, -1);  // lowest vertex index of each component
    for (std::size_t v = 0; v < nv; ++v)
      if (used[v] && rep[comp_id[v]] < 0) rep[comp_id[v]] = static_cast<long>(v);
    for (long c = 0; c < nc && !inward_err; ++c) {
      long depth = 0, container = -1;
      if (nc > 1)
        for (long d = 0; d < nc; ++d)
          if (d != c && point_inside_component(m, comp_id, d, m.vertices[rep[c]])) {
            ++depth;
            container = d;
          }
      const int want = depth % 2 == 0 ? 1 : -1;
      if (sgn(r.component_volumes[c]) == want) {
        if (depth % 2 == 1) ++r.cavities;
        continue;
      }
      r.outward = false;
      if (depth % 2 == 0)
        inward_err = Error(ErrorCode::mesh_inward_orientation,
                           "component " + std::to_string(c) + " (face " + std::to_string(first_face[c]) +
                               ") has signed volume " + to_string(r.component_volumes[c]) +
                               " <= 0 and is not inside another shell: faces point inward",
                           first_face[c]);
      else
        inward_err = Error(ErrorCode::mesh_inward_orientation,
                           "component " + std::to_string(c) + " (face " + std::to_string(first_face[c]) +
                               ") lies inside component " + std::to_string(container) +
                               " but is oriented outward (winding number 2); a cavity must point inward",
                           first_face[c]);
    }
  }

  // the first failed check, in this order (docs/geom3d.md)
  if (nf == 0) r.error = Error(ErrorCode::mesh_open, "the mesh has no faces");
  else if (r.degenerate_faces > 0)
    r.error = Error(ErrorCode::mesh_degenerate_face,
                    "face " + std::to_string(r.first_degenerate_faces[0]) + " is degenerate (" +
                        std::to_string(r.degenerate_faces) + " degenerate faces)",
                    r.first_degenerate_faces[0]);
  else if (open_err) r.error = open_err;
  else if (nm_err) r.error = nm_err;
  else if (orient_err) r.error = orient_err;
  else if (selfx_err) r.error = selfx_err;
  else if (inward_err) r.error = inward_err;
  // --require-simple: the solid's own defects first (genus, shells), then stray vertices, so each
  // stones3d edge case gets its specific error (issue #4).
  else if (opt.require_simple && r.genus && *r.genus != 0)
    r.error = Error(ErrorCode::mesh_genus, "the surface has genus " + std::to_string(*r.genus) + " (a simple stone has 0)");
  else if (opt.require_simple && r.components != 1)
    r.error = Error(ErrorCode::mesh_multiple_components,
                    "the mesh has " + std::to_string(r.components) + " components (a simple stone has one)",
                    first_face.size() > 1 ? std::optional<long>(first_face[1]) : std::nullopt);
  else if (opt.require_simple && r.unused_vertices > 0)
    r.error = Error(ErrorCode::mesh_unused_vertices,
                    std::to_string(r.unused_vertices) + " vertices are not used by any face (first: " +
                        std::to_string(r.first_unused_vertices[0]) + ")",
                    std::nullopt, r.first_unused_vertices[0]);
  r.valid = !r.error.has_value();
  return r;
}

void require_valid_solid(const Mesh& m, long item) {
  const MeshReport r = check_mesh(m);
  if (!r.valid) {
    const Error& e = *r.error;
    throw Error(e.code(), "mesh " + std::to_string(item) + ": " + e.message(), item, e.vertex());
  }
}

}  // namespace packoracle
