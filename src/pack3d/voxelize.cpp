// Exact conservative voxelization and the integer cross-correlation (issue #11 §2.2; see
// packoracle/pack3d_voxel.hpp and docs/pack3d.md). Coordinates are scaled by 2L (L = lcm of every
// denominator) to exact integers; the separating-axis test runs on __int128 when every scaled value is
// below 2^38 (then every intermediate is below 2^125, see sat_meets), else on GMP integers.
#include <gmpxx.h>

#include <algorithm>
#include <deque>

#include "packoracle/error.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_voxel.hpp"
#include "packoracle/resource_limits.hpp"
#include "src/pack3d/solid_ops.hpp"

namespace packoracle {

const char* to_string(VoxelOccupancy o) { return o == VoxelOccupancy::closed ? "closed" : "open"; }

bool VoxelGrid::occupied(long x, long y, long z) const {
  if (x < lo[0] || y < lo[1] || z < lo[2] || x >= lo[0] + n[0] || y >= lo[1] + n[1] || z >= lo[2] + n[2]) return false;
  return cells[static_cast<std::size_t>(((z - lo[2]) * n[0] + (x - lo[0])) * n[1] + (y - lo[1]))] != 0;
}

std::size_t VoxelGrid::count() const { return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), 1)); }

long Correlation::at(long ax, long ay, long az) const {
  return value[static_cast<std::size_t>(((az - a_lo[2]) * count[0] + (ax - a_lo[0])) * count[1] + (ay - a_lo[1]))];
}

namespace {

using i128 = __int128;

template <class T>
T tabs(const T& x) { return x < 0 ? T(-x) : x; }

// Separating-axis test of the box [−h, h]³ against the triangle v (coordinates relative to the box
// centre): the 3 box normals, the 9 cross products u_i × e_j and the triangle normal, the 13 facet
// normals of box ⊕ (−triangle) (zero axes skipped). closed: separated iff some projection gap is
// positive; open box: iff some gap is ≥ 0 (the open box projects to an open interval).
// Bounds for T = __int128 with |v| ≤ 2^39, h ≤ 2^38: |e| ≤ 2^40, |u × e| ≤ 2^40, projections ≤ 2^81,
// |n| ≤ 2^81, n·v ≤ 3·2^120, h·|n|₁ ≤ 3·2^119: all below 2^127.
template <class T>
bool sat_meets(const T (&v)[3][3], const T& h, bool open) {
  auto separated = [open](const T& lo, const T& hi, const T& r) { return open ? (lo >= r || hi <= -r) : (lo > r || hi < -r); };
  for (int i = 0; i < 3; ++i) {
    const T lo = std::min({v[0][i], v[1][i], v[2][i]}), hi = std::max({v[0][i], v[1][i], v[2][i]});
    if (separated(lo, hi, h)) return false;
  }
  T e[3][3];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) e[j][i] = v[(j + 1) % 3][i] - v[j][i];
  for (int i = 0; i < 3; ++i) {
    const int a1 = (i + 1) % 3, a2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      // axis u_i × e_j has components a1: −e[a2], a2: +e[a1] (and 0 on axis i)
      const T c1 = -e[j][a2], c2 = e[j][a1];
      if (c1 == 0 && c2 == 0) continue;
      T p[3];
      for (int k = 0; k < 3; ++k) p[k] = c1 * v[k][a1] + c2 * v[k][a2];
      const T r = h * (tabs(c1) + tabs(c2));
      if (separated(std::min({p[0], p[1], p[2]}), std::max({p[0], p[1], p[2]}), r)) return false;
    }
  }
  const T n0 = e[0][1] * e[1][2] - e[0][2] * e[1][1], n1 = e[0][2] * e[1][0] - e[0][0] * e[1][2],
          n2 = e[0][0] * e[1][1] - e[0][1] * e[1][0];
  if (n0 != 0 || n1 != 0 || n2 != 0) {
    const T d = n0 * v[0][0] + n1 * v[0][1] + n2 * v[0][2];
    const T r = h * (tabs(n0) + tabs(n1) + tabs(n2));
    if (separated(d, d, r)) return false;
  }
  return true;
}

mpz_class lcm_den(const mpz_class& l, const Rational& q) {
  mpz_class r;
  mpz_lcm(r.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  return r;
}

// The exact grid geometry scaled to integers: coordinate x ↦ 2L·x; voxel k has centre
// o2 + (2k+1)·h and half side h = L·side on every axis.
struct Scaled {
  mpz_class twoL;
  mpz_class o2[3];
  mpz_class h;
  std::vector<std::array<mpz_class, 3>> verts;
  bool small = false;  // every |value| (vertices, centres of the voxels in range, h) < 2^38
  std::vector<std::array<i128, 3>> verts128;
  i128 o2_128[3] = {0, 0, 0}, h128 = 0;

  mpz_class scale(const Rational& x) const {
    const mpz_class num = x.get_num() * twoL;
    return num / x.get_den();  // exact: twoL is a multiple of the denominator
  }
};

i128 to_i128(const mpz_class& z) {  // precondition |z| < 2^62·2^62
  const bool neg = z < 0;
  mpz_class a = neg ? mpz_class(-z) : z;
  const mpz_class lo = a & mpz_class("18446744073709551615"), hi = a >> 64;
  i128 r = (static_cast<i128>(hi.get_ui()) << 64) | static_cast<i128>(lo.get_ui());
  return neg ? -r : r;
}

bool fits38(const mpz_class& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) <= 37 || (z < 0 ? -z : z) < (mpz_class(1) << 38); }

Scaled make_scaled(const Mesh& m, const Point3& origin, const Rational& side) {
  Scaled s;
  mpz_class l = side.get_den();
  for (const Point3& p : m.vertices) l = lcm_den(lcm_den(lcm_den(l, p.x), p.y), p.z);
  l = lcm_den(lcm_den(lcm_den(l, origin.x), origin.y), origin.z);
  s.twoL = 2 * l;
  s.o2[0] = s.scale(origin.x), s.o2[1] = s.scale(origin.y), s.o2[2] = s.scale(origin.z);
  s.h = s.scale(side) / 2;
  s.verts.reserve(m.vertices.size());
  for (const Point3& p : m.vertices) s.verts.push_back({s.scale(p.x), s.scale(p.y), s.scale(p.z)});
  return s;
}

// Decides whether the __int128 path is proven safe for voxel indices in [lo, lo + n).
void settle_small(Scaled& s, const std::array<long, 3>& lo, const std::array<long, 3>& n) {
  bool ok = fits38(s.h);
  for (const auto& v : s.verts)
    for (int i = 0; i < 3 && ok; ++i) ok = fits38(v[i]);
  for (int i = 0; i < 3 && ok; ++i) {
    const mpz_class c0 = s.o2[i] + (2 * mpz_class(lo[i]) + 1) * s.h, c1 = s.o2[i] + (2 * mpz_class(lo[i] + n[i]) - 1) * s.h;
    ok = fits38(c0) && fits38(c1) && fits38(s.o2[i]);
  }
  s.small = ok;
  if (!ok) return;
  s.h128 = to_i128(s.h);
  for (int i = 0; i < 3; ++i) s.o2_128[i] = to_i128(s.o2[i]);
  s.verts128.clear();
  for (const auto& v : s.verts) s.verts128.push_back({to_i128(v[0]), to_i128(v[1]), to_i128(v[2])});
}

bool scaled_meets(const Scaled& s, const std::array<std::uint32_t, 3>& f, const std::array<long, 3>& k, bool open) {
  if (s.small) {
    i128 v[3][3];
    for (int i = 0; i < 3; ++i) {
      const i128 c = s.o2_128[i] + (2 * static_cast<i128>(k[i]) + 1) * s.h128;
      for (int j = 0; j < 3; ++j) v[j][i] = s.verts128[f[j]][i] - c;
    }
    return sat_meets(v, s.h128, open);
  }
  mpz_class v[3][3];
  for (int i = 0; i < 3; ++i) {
    const mpz_class c = s.o2[i] + (2 * mpz_class(k[i]) + 1) * s.h;
    for (int j = 0; j < 3; ++j) v[j][i] = s.verts[f[j]][i] - c;
  }
  return sat_meets(v, s.h, open);
}

// Closed-box candidate index range of [xlo, xhi] (scaled): k with box meeting the interval.
void candidate_range(const Scaled& s, int axis, const mpz_class& xlo, const mpz_class& xhi, long& kmin, long& kmax) {
  const mpz_class side2 = 2 * s.h;
  mpz_class a = xlo - s.o2[axis], b = xhi - s.o2[axis], q;
  mpz_cdiv_q(q.get_mpz_t(), a.get_mpz_t(), side2.get_mpz_t());
  if (!q.fits_slong_p()) throw Error(ErrorCode::input_too_large, "pack3d voxel: voxel index out of range");
  kmin = q.get_si() - 1;
  mpz_fdiv_q(q.get_mpz_t(), b.get_mpz_t(), side2.get_mpz_t());
  if (!q.fits_slong_p()) throw Error(ErrorCode::input_too_large, "pack3d voxel: voxel index out of range");
  kmax = q.get_si();
}

// Surface classes over the index box [lo, lo + n): 0 = the closed voxel meets no triangle, 1 = only
// the closed voxel meets one (touching), 2 = the open voxel meets one. need_open = false: 1 and 2
// are not distinguished (every meeting voxel is 2).
struct Classes {
  std::array<long, 3> lo, n;
  std::vector<std::uint8_t> cls;
  std::size_t idx(long x, long y, long z) const {
    return static_cast<std::size_t>(((z - lo[2]) * n[0] + (x - lo[0])) * n[1] + (y - lo[1]));
  }
};

constexpr std::size_t kMaxVoxels = std::size_t(1) << 31;

std::size_t box_cells(const std::array<long, 3>& n) {
  long double c = 1;
  for (long v : n) c *= static_cast<long double>(std::max(v, 0L));
  if (c > static_cast<long double>(kMaxVoxels))
    throw Error(ErrorCode::input_too_large, "pack3d voxel: more than 2^31 voxels in one grid (choose a larger --voxel)");
  return static_cast<std::size_t>(c);
}

Classes surface_classes(const Mesh& m, Scaled& s, const std::array<long, 3>& lo, const std::array<long, 3>& n, bool need_open) {
  Classes c{lo, n, std::vector<std::uint8_t>(box_cells(n), 0)};
  settle_small(s, lo, n);
  for (const auto& f : m.faces) {
    limits::checkpoint();
    long kmin[3], kmax[3];
    for (int i = 0; i < 3; ++i) {
      const mpz_class& a = s.verts[f[0]][i];
      const mpz_class& b = s.verts[f[1]][i];
      const mpz_class& d = s.verts[f[2]][i];
      candidate_range(s, i, std::min({a, b, d}), std::max({a, b, d}), kmin[i], kmax[i]);
      kmin[i] = std::max(kmin[i], lo[i]);
      kmax[i] = std::min(kmax[i], lo[i] + n[i] - 1);
    }
    for (long z = kmin[2]; z <= kmax[2]; ++z)
      for (long x = kmin[0]; x <= kmax[0]; ++x)
        for (long y = kmin[1]; y <= kmax[1]; ++y) {
          std::uint8_t& cl = c.cls[c.idx(x, y, z)];
          if (cl == 2) continue;
          const std::array<long, 3> k{x, y, z};
          if (!need_open) {
            if (scaled_meets(s, f, k, false)) cl = 2;
          } else if (scaled_meets(s, f, k, true)) {
            cl = 2;
          } else if (cl == 0 && scaled_meets(s, f, k, false)) {
            cl = 1;
          }
        }
  }
  return c;
}

Point3 centre(const Point3& origin, const Rational& side, long x, long y, long z) {
  const Rational half = side / 2;
  return {origin.x + side * x + half, origin.y + side * y + half, origin.z + side * z + half};
}

// inside[i] for every class-0 voxel: its 6-connected component of class-0 voxels (closed boxes
// sharing a face: a connected set missing the surface) is wholly inside or outside; one exact side
// test per component; a component touching the box border is outside when border_outside.
std::vector<std::uint8_t> resolve_inside(const Classes& c, const Point3& origin, const Rational& side,
                                         const std::function<int(const Point3&)>& inside, bool border_outside) {
  std::vector<std::uint8_t> in(c.cls.size(), 0);
  std::vector<char> seen(c.cls.size(), 0);
  std::vector<std::array<long, 3>> comp;
  for (long z = c.lo[2]; z < c.lo[2] + c.n[2]; ++z)
    for (long x = c.lo[0]; x < c.lo[0] + c.n[0]; ++x)
      for (long y = c.lo[1]; y < c.lo[1] + c.n[1]; ++y) {
        const std::size_t i0 = c.idx(x, y, z);
        if (c.cls[i0] != 0 || seen[i0]) continue;
        comp.clear();
        comp.push_back({x, y, z});
        seen[i0] = 1;
        bool border = false;
        for (std::size_t q = 0; q < comp.size(); ++q) {
          const auto k = comp[q];
          for (int ax = 0; ax < 3; ++ax)
            for (int d = -1; d <= 1; d += 2) {
              auto nb = k;
              nb[ax] += d;
              if (nb[ax] < c.lo[ax] || nb[ax] >= c.lo[ax] + c.n[ax]) {
                border = true;
                continue;
              }
              const std::size_t j = c.idx(nb[0], nb[1], nb[2]);
              if (c.cls[j] == 0 && !seen[j]) seen[j] = 1, comp.push_back(nb);
            }
        }
        bool is_in = false;
        if (!(border && border_outside)) {
          const int sd = inside(centre(origin, side, x, y, z));
          if (sd == 0) throw Error(ErrorCode::internal, "pack3d voxel: a voxel centre missing every triangle lies on the surface");
          is_in = sd > 0;
        }
        if (is_in)
          for (const auto& k : comp) in[c.idx(k[0], k[1], k[2])] = 1;
      }
  return in;
}

int side_of_touching(const std::function<int(const Point3&)>& inside, const Point3& p) {
  const int sd = inside(p);
  if (sd == 0) throw Error(ErrorCode::internal, "pack3d voxel: the centre of a voxel whose open box misses the surface lies on it");
  return sd;
}

}  // namespace

bool voxel_meets_triangle(const Point3& lo, const Rational& side, const std::array<Point3, 3>& t, bool open_box) {
  Mesh m;
  m.vertices.assign(t.begin(), t.end());
  m.faces.push_back({0, 1, 2});
  Scaled s = make_scaled(m, lo, side);
  settle_small(s, {0, 0, 0}, {1, 1, 1});
  return scaled_meets(s, m.faces[0], {0, 0, 0}, open_box);
}

VoxelGrid voxelize_solid(const Mesh& mesh, const Point3& origin, const Rational& side, VoxelOccupancy model,
                         const std::function<int(const Point3&)>& inside) {
  if (sgn(side) <= 0) throw Error(ErrorCode::invalid_argument, "voxel side must be > 0");
  VoxelGrid g;
  if (mesh.faces.empty()) return g;
  Scaled s = make_scaled(mesh, origin, side);
  // candidate box of the whole mesh (closed), padded by one voxel: the padding lies strictly outside
  // the bbox (candidate_range), so border components are outside.
  std::array<long, 3> lo, hi;
  for (int i = 0; i < 3; ++i) {
    mpz_class a = s.verts[mesh.faces[0][0]][i], b = a;
    for (const auto& f : mesh.faces)
      for (auto vi : f) a = std::min(a, s.verts[vi][i]), b = std::max(b, s.verts[vi][i]);
    candidate_range(s, i, a, b, lo[i], hi[i]);
    lo[i] -= 1, hi[i] += 1;
  }
  const std::array<long, 3> n{hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
  const bool open = model == VoxelOccupancy::open;
  const Classes c = surface_classes(mesh, s, lo, n, open);
  const std::vector<std::uint8_t> in = resolve_inside(c, origin, side, inside, true);
  std::vector<std::uint8_t> occ(c.cls.size(), 0);
  std::array<long, 3> tlo{hi[0], hi[1], hi[2]}, thi{lo[0], lo[1], lo[2]};
  for (long z = lo[2]; z <= hi[2]; ++z)
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y) {
        const std::size_t i = c.idx(x, y, z);
        bool o = c.cls[i] == 2 || (c.cls[i] == 0 && in[i]);
        if (c.cls[i] == 1) o = side_of_touching(inside, centre(origin, side, x, y, z)) > 0;
        if (!o) continue;
        occ[i] = 1;
        const long k[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) tlo[a] = std::min(tlo[a], k[a]), thi[a] = std::max(thi[a], k[a]);
      }
  if (tlo[0] > thi[0]) return g;
  g.lo = tlo;
  g.n = {thi[0] - tlo[0] + 1, thi[1] - tlo[1] + 1, thi[2] - tlo[2] + 1};
  g.cells.assign(box_cells(g.n), 0);
  for (long z = tlo[2]; z <= thi[2]; ++z)
    for (long x = tlo[0]; x <= thi[0]; ++x)
      for (long y = tlo[1]; y <= thi[1]; ++y)
        g.cells[static_cast<std::size_t>(((z - tlo[2]) * g.n[0] + (x - tlo[0])) * g.n[1] + (y - tlo[1]))] = occ[c.idx(x, y, z)];
  return g;
}

namespace {
long whole_voxels(const Rational& extent, const Rational& side) {
  if (sgn(extent) <= 0) return 0;
  mpz_class q;
  const Rational r = extent / side;
  mpz_fdiv_q(q.get_mpz_t(), r.get_num_mpz_t(), r.get_den_mpz_t());
  if (!q.fits_slong_p() || q > 1000000000) throw Error(ErrorCode::input_too_large, "pack3d voxel: container too large for this --voxel");
  return q.get_si();
}
}  // namespace

VoxelGrid container_voxels(const Scene& scene, const Rational& side) {
  if (sgn(side) <= 0) throw Error(ErrorCode::invalid_argument, "voxel side must be > 0");
  const Box3& b = scene.box;
  VoxelGrid g;
  g.n = {whole_voxels(b.max.x - b.min.x, side), whole_voxels(b.max.y - b.min.y, side), whole_voxels(b.max.z - b.min.z, side)};
  g.cells.assign(box_cells(g.n), 0);
  if (scene.container_kind == Scene::ContainerKind::box || g.cells.empty()) return g;
  // mesh container: blocked unless the closed voxel lies in the closed container
  const Mesh& m = scene.container_mesh;
  Scaled s = make_scaled(m, b.min, side);
  const Classes c = surface_classes(m, s, g.lo, g.n, true);
  const detail3d::ExactSolid solid(m);
  const std::function<int(const Point3&)> inside = [&solid](const Point3& p) { return solid.side(p); };
  const std::vector<std::uint8_t> in = resolve_inside(c, b.min, side, inside, false);
  for (std::size_t i = 0; i < c.cls.size(); ++i) {
    bool free = c.cls[i] == 0 && in[i];
    if (c.cls[i] == 1) {
      const long y = static_cast<long>(i % g.n[1]), x = static_cast<long>(i / g.n[1] % g.n[0]),
                 z = static_cast<long>(i / g.n[1] / g.n[0]);
      free = side_of_touching(inside, centre(b.min, side, x, y, z)) > 0;
    }
    g.cells[i] = free ? 0 : 1;
  }
  return g;
}

Correlation cross_correlation(const VoxelGrid& o, const VoxelGrid& m) {
  Correlation c;
  for (int i = 0; i < 3; ++i) {
    c.a_lo[i] = o.lo[i] - m.lo[i];
    c.count[i] = std::max(0L, o.n[i] - m.n[i] + 1);
  }
  c.value.assign(box_cells(c.count), 0);
  for (long az = 0; az < c.count[2]; ++az)
    for (long ax = 0; ax < c.count[0]; ++ax)
      for (long ay = 0; ay < c.count[1]; ++ay) {
        long sum = 0;
        for (long z = 0; z < m.n[2]; ++z)
          for (long x = 0; x < m.n[0]; ++x)
            for (long y = 0; y < m.n[1]; ++y)
              sum += long(m.cells[static_cast<std::size_t>((z * m.n[0] + x) * m.n[1] + y)]) *
                     long(o.cells[static_cast<std::size_t>(((az + z) * o.n[0] + ax + x) * o.n[1] + ay + y)]);
        c.value[static_cast<std::size_t>((az * c.count[0] + ax) * c.count[1] + ay)] = sum;
      }
  return c;
}

}  // namespace packoracle
