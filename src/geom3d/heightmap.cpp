// heightmap-check (§2.1, issue #4): the exact column profile B(m) = min z, T(m) = max z of the
// solid over each closed grid cell m = [i h,(i+1) h] × [j h,(j+1) h], against the profile sampled
// the way a fast packer does. Exactness: the solid ∩ column is a polytope whose lowest/highest
// point lies on the surface, i.e. on some triangle ∩ column; that convex polygon is computed by
// exact Sutherland–Hodgman clipping of the 3D triangle against the four closed half-spaces of the
// column, and its z-extremes are attained at its vertices.
#include "packoracle/heightmap_check.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "packoracle/error.hpp"

namespace packoracle {
namespace {

using Poly = std::vector<Point3>;

// floor / ceil of a rational as long
long floor_q(const Rational& q) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  if (!f.fits_slong_p()) throw Error(ErrorCode::resource_limit, "grid index out of range (pitch too small)");
  return f.get_si();
}
long ceil_q(const Rational& q) {
  mpz_class c;
  mpz_cdiv_q(c.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  if (!c.fits_slong_p()) throw Error(ErrorCode::resource_limit, "grid index out of range (pitch too small)");
  return c.get_si();
}

// keeps the part of `in` with s·coord(p) ≥ s·c (closed half-space); axis 0 = x, 1 = y
Poly clip(const Poly& in, int axis, const Rational& c, int s) {
  Poly out;
  const std::size_t n = in.size();
  auto val = [&](const Point3& p) { return Rational(s * ((axis == 0 ? p.x : p.y) - c)); };
  for (std::size_t k = 0; k < n; ++k) {
    const Point3 &p = in[k], &q = in[(k + 1) % n];
    const Rational vp = val(p), vq = val(q);
    if (sgn(vp) >= 0) out.push_back(p);
    if ((sgn(vp) > 0 && sgn(vq) < 0) || (sgn(vp) < 0 && sgn(vq) > 0)) {
      const Rational t = vp / (vp - vq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)});
    }
  }
  return out;
}


Rational orient2(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by, const Rational& cx,
                 const Rational& cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace

ColumnGrid column_grid(const Mesh& mesh, const Rational& h) {
  if (sgn(h) <= 0) throw Error(ErrorCode::invalid_argument, "--pitch must be > 0");
  if (mesh.faces.empty()) throw Error(ErrorCode::mesh_open, "the mesh has no faces");
  // grid over the xy bbox of the used vertices
  Rational xmin, xmax, ymin, ymax;
  bool first = true;
  for (const auto& f : mesh.faces)
    for (auto v : f) {
      const Point3& p = mesh.vertices.at(v);
      if (first) {
        xmin = xmax = p.x, ymin = ymax = p.y;
        first = false;
      }
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
  ColumnGrid g;
  g.i_min = floor_q(xmin / h), g.i_max = std::max(g.i_min, ceil_q(xmax / h) - 1);
  g.j_min = floor_q(ymin / h), g.j_max = std::max(g.j_min, ceil_q(ymax / h) - 1);
  return g;
}

namespace {

// closed-cell index range of [lo, hi] along one axis, clamped to the grid
std::pair<long, long> cell_range(const Rational& lo, const Rational& hi, const Rational& h, long gmin, long gmax) {
  return std::make_pair(std::max(gmin, ceil_q(lo / h) - 1), std::min(gmax, floor_q(hi / h)));
}

using CellMap = std::map<std::pair<long, long>, std::pair<Rational, Rational>>;  // (j, i) -> (min z, max z)

void widen(CellMap& cells, long i, long j, const Rational& z) {
  auto [it, fresh] = cells.try_emplace({j, i}, z, z);
  if (fresh) return;
  if (z < it->second.first) it->second.first = z;
  if (z > it->second.second) it->second.second = z;
}

std::vector<ColumnCell> to_cells(const CellMap& cells) {
  std::vector<ColumnCell> out;
  out.reserve(cells.size());
  for (const auto& [key, bt] : cells) out.push_back({key.second, key.first, bt.first, bt.second});
  return out;
}

}  // namespace

std::vector<ColumnCell> exact_column_profile(const Mesh& mesh, const Rational& h) {
  const ColumnGrid g = column_grid(mesh, h);
  CellMap cells;
  for (const auto& f : mesh.faces) {
    const Point3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const auto [i0, i1] = cell_range(std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}), h, g.i_min, g.i_max);
    const auto [j0, j1] = cell_range(std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}), h, g.j_min, g.j_max);
    for (long i = i0; i <= i1; ++i) {
      const Poly px = clip(clip({a, b, c}, 0, i * h, 1), 0, (i + 1) * h, -1);
      if (px.empty()) continue;
      for (long j = j0; j <= j1; ++j) {
        const Poly p = clip(clip(px, 1, j * h, 1), 1, (j + 1) * h, -1);
        for (const Point3& q : p) widen(cells, i, j, q.z);
      }
    }
  }
  return to_cells(cells);
}

std::vector<ColumnCell> sampled_column_profile(const Mesh& mesh, const Rational& h) {
  const ColumnGrid g = column_grid(mesh, h);
  CellMap cells;
  // a sample (x, y, z) counts for every closed cell containing (x, y)
  auto sample = [&](const Rational& x, const Rational& y, const Rational& z) {
    const auto [i0, i1] = cell_range(x, x, h, g.i_min, g.i_max);
    const auto [j0, j1] = cell_range(y, y, h, g.j_min, g.j_max);
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) widen(cells, i, j, z);
  };
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& f : mesh.faces)
    for (auto v : f) used[v] = 1;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v]) sample(mesh.vertices[v].x, mesh.vertices[v].y, mesh.vertices[v].z);
  const Rational half = h / 2;
  for (const auto& f : mesh.faces) {
    const Point3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    sample((a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3);  // centroid
    const Rational area2 = orient2(a.x, a.y, b.x, b.y, c.x, c.y);
    if (sgn(area2) == 0) continue;  // vertical triangle: no cell centre has a unique z on it
    const long i0 = ceil_q((std::min({a.x, b.x, c.x}) - half) / h), i1 = floor_q((std::max({a.x, b.x, c.x}) - half) / h);
    const long j0 = ceil_q((std::min({a.y, b.y, c.y}) - half) / h), j1 = floor_q((std::max({a.y, b.y, c.y}) - half) / h);
    for (long i = std::max(i0, g.i_min); i <= std::min(i1, g.i_max); ++i)
      for (long j = std::max(j0, g.j_min); j <= std::min(j1, g.j_max); ++j) {
        const Rational x = i * h + half, y = j * h + half;
        const Rational la = orient2(x, y, b.x, b.y, c.x, c.y) / area2;
        const Rational lb = orient2(a.x, a.y, x, y, c.x, c.y) / area2;
        const Rational lc = 1 - la - lb;
        if (sgn(la) < 0 || sgn(lb) < 0 || sgn(lc) < 0) continue;  // centre outside the projection
        sample(x, y, la * a.z + lb * b.z + lc * c.z);
      }
  }
  return to_cells(cells);
}

HeightmapReport heightmap_check(const Mesh& mesh, const Rational& h) {
  const ColumnGrid g = column_grid(mesh, h);
  HeightmapReport r;
  r.pitch = h;
  r.i_min = g.i_min, r.i_max = g.i_max, r.j_min = g.j_min, r.j_max = g.j_max;
  const std::vector<ColumnCell> exact = exact_column_profile(mesh, h);
  std::map<std::pair<long, long>, const ColumnCell*> sampled;  // a sample lies on the surface: in a solid cell
  const std::vector<ColumnCell> samples = sampled_column_profile(mesh, h);
  for (const ColumnCell& c : samples) sampled[{c.j, c.i}] = &c;
  for (const ColumnCell& c : exact) {
    HeightCell hc;
    hc.j = c.j, hc.i = c.i;
    hc.bottom = c.bottom, hc.top = c.top;
    ++r.cells_with_solid;
    const auto it = sampled.find({c.j, c.i});
    if (it != sampled.end()) {
      const ColumnCell& s = *it->second;
      hc.sampled_bottom = s.bottom, hc.sampled_top = s.top;
      Rational d = 0;
      if (s.bottom - c.bottom > d) d = s.bottom - c.bottom;
      if (c.top - s.top > d) d = c.top - s.top;
      hc.deficit = d;
    } else {
      ++r.cells_without_sample;
      hc.deficit = c.top - c.bottom;
    }
    if (!hc.conservative()) ++r.non_conservative;
    if (!hc.conservative() && (!r.worst_cell || hc.deficit > r.worst_deficit)) {
      r.worst_deficit = hc.deficit;
      r.worst_cell = r.cells.size();
    }
    r.cells.push_back(std::move(hc));
  }
  r.conservative = r.non_conservative == 0;
  return r;
}

const char* to_string(DeficitKind k) {
  switch (k) {
    case DeficitKind::conservative: return "conservative";
    case DeficitKind::no_sample: return "no_sample";
    case DeficitKind::bottom: return "bottom";
    case DeficitKind::top: return "top";
    case DeficitKind::bottom_and_top: return "bottom_and_top";
  }
  return "?";
}

}  // namespace packoracle
