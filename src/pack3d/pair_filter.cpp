// Floating-point filter of certify3d's pair relations (issue #12; proof: docs/filtered_kernel.md §9).
#include "src/pack3d/pair_filter.hpp"

#include <algorithm>
#include <numeric>

namespace packoracle::detail3d {
namespace {

using Box6 = std::array<double, 6>;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool meet(const Box6& a, const Box6& b) {
  return a[0] <= b[3] && b[0] <= a[3] && a[1] <= b[4] && b[1] <= a[4] && a[2] <= b[5] && b[2] <= a[5];
}
Box6 intersect(const Box6& a, const Box6& b) {
  return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2]),
          std::min(a[3], b[3]), std::min(a[4], b[4]), std::min(a[5], b[5])};
}
Box6 box_of(const fk::FVec3& p) {
  return {fk::lower(p.x), fk::lower(p.y), fk::lower(p.z), fk::upper(p.x), fk::upper(p.y), fk::upper(p.z)};
}
void join(Box6& a, const Box6& b) {
  for (int k = 0; k < 3; ++k) a[k] = std::min(a[k], b[k]), a[k + 3] = std::max(a[k + 3], b[k + 3]);
}
// The exact point is strictly outside the closed exact box contained in b.
bool strictly_outside(const fk::FVec3& p, const Box6& b) {
  const Box6 q = box_of(p);
  for (int k = 0; k < 3; ++k)
    if (q[k + 3] < b[k] || q[k] > b[k + 3]) return true;
  return false;
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

struct Tri {
  const Mesh& m;
  const FilterMesh& f;
  const fk::FVec3& vert(std::size_t face, int k) const { return f.v[m.faces[face][k]]; }
  // sign of the exact n·(p − v0) for the face's plane: ±1 or kUnknown
  int side(std::size_t face, const fk::FVec3& p) const { return fk::sign(fk::dot(f.normal[face], fk::sub(p, vert(face, 0)))); }
};

// 0: the closed triangles are certainly disjoint (a face plane strictly separates them);
// 1: an edge of one crosses the other's open triangle transversally (interiors overlap, §9);
// 2: unknown.
int triangle_pair(const Tri& A, std::size_t fa, const Tri& B, std::size_t fb) {
  int sa[3], sb[3];
  for (int k = 0; k < 3; ++k) sa[k] = B.side(fb, A.vert(fa, k));
  if (sa[0] != fk::kUnknown && sa[0] == sa[1] && sa[1] == sa[2]) return 0;
  for (int k = 0; k < 3; ++k) sb[k] = A.side(fa, B.vert(fb, k));
  if (sb[0] != fk::kUnknown && sb[0] == sb[1] && sb[1] == sb[2]) return 0;
  // edge (p, q) of one triangle with endpoints certified on opposite sides of the other's plane,
  // whose line passes strictly inside that triangle (three orientations of one certified sign)
  auto crosses = [](const Tri& E, std::size_t fe, const int* s, const Tri& T, std::size_t ft) {
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      if (s[k] == fk::kUnknown || s[k1] == fk::kUnknown || s[k] == s[k1]) continue;
      const fk::FVec3 &p = E.vert(fe, k), &q = E.vert(fe, k1);
      const int o0 = fk::orient3(p, q, T.vert(ft, 0), T.vert(ft, 1));
      if (o0 == fk::kUnknown) continue;
      if (fk::orient3(p, q, T.vert(ft, 1), T.vert(ft, 2)) == o0 && fk::orient3(p, q, T.vert(ft, 2), T.vert(ft, 0)) == o0)
        return true;
    }
    return false;
  };
  if (crosses(A, fa, sa, B, fb) || crosses(B, fb, sb, A, fa)) return 1;
  return 2;
}

// Faces of m whose boxes meet r, sorted by their lower coordinate on `axis`.
std::vector<std::uint32_t> faces_in(const FilterMesh& f, const Box6& r, int axis) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < f.fbox.size(); ++i)
    if (meet(f.fbox[i], r)) out.push_back(i);
  std::sort(out.begin(), out.end(), [&](std::uint32_t a, std::uint32_t b) { return f.fbox[a][axis] < f.fbox[b][axis]; });
  return out;
}

// Every face component of `a` has a vertex strictly outside the box of b's surface.
bool components_outside(const Mesh& a, const FilterMesh& fa, const Box6& b) {
  std::vector<char> done(fa.components, 0);
  std::uint32_t left = fa.components;
  for (std::uint32_t i = 0; i < a.vertices.size() && left; ++i) {
    const std::uint32_t c = fa.component[i];
    if (c == ~0u || done[c] || !strictly_outside(fa.v[i], b)) continue;
    done[c] = 1, --left;
  }
  return left == 0;
}

}  // namespace

FilterMesh filter_mesh(const Mesh& m) {
  FilterMesh f;
  f.v.reserve(m.vertices.size());
  for (const Point3& p : m.vertices) f.v.push_back({fk::approx(p.x), fk::approx(p.y), fk::approx(p.z)});
  f.box = {kInf, kInf, kInf, -kInf, -kInf, -kInf};
  const std::uint32_t n = static_cast<std::uint32_t>(m.vertices.size());
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& t : m.faces) {
    Box6 b = box_of(f.v[t[0]]);
    join(b, box_of(f.v[t[1]]));
    join(b, box_of(f.v[t[2]]));
    f.fbox.push_back(b);
    join(f.box, b);
    f.normal.push_back(fk::cross(fk::sub(f.v[t[1]], f.v[t[0]]), fk::sub(f.v[t[2]], f.v[t[0]])));
    parent[find(parent, t[1])] = find(parent, t[0]);
    parent[find(parent, t[2])] = find(parent, t[0]);
  }
  std::vector<char> used(n, 0);
  for (const auto& t : m.faces) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  std::vector<std::uint32_t> id(n, ~0u);
  f.component.assign(n, ~0u);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!used[i]) continue;
    const std::uint32_t r = find(parent, i);
    if (id[r] == ~0u) id[r] = f.components++;
    f.component[i] = id[r];
  }
  return f;
}

FilterVerdict filter_pair(const Mesh& a, const FilterMesh& fa, const Mesh& b, const FilterMesh& fb) {
  const Tri A{a, fa}, B{b, fb};
  if (meet(fa.box, fb.box)) {
    // Sweep of the faces in the common box along its longest axis (issue #12: along x, the faces of a
    // wall x = c would all be active at once): every pair whose boxes meet is tested. The verdict
    // does not depend on the order (overlap iff some pair crosses).
    const Box6 r = intersect(fa.box, fb.box);
    int ax = 0;
    for (int k = 1; k < 3; ++k)
      if (r[k + 3] - r[k] > r[ax + 3] - r[ax]) ax = k;
    const std::vector<std::uint32_t> la = faces_in(fa, r, ax), lb = faces_in(fb, r, ax);
    bool unknown = false;
    std::size_t j0 = 0;
    std::vector<std::uint32_t> active;  // faces of b with lower end ≤ the current face's upper end
    for (std::uint32_t ia : la) {
      const Box6& ba = fa.fbox[ia];
      while (j0 < lb.size() && fb.fbox[lb[j0]][ax] <= ba[ax + 3]) active.push_back(lb[j0++]);
      for (std::size_t k = 0; k < active.size();) {
        const Box6& bb = fb.fbox[active[k]];
        if (bb[ax + 3] < ba[ax]) {  // ends before this face (and every later one, sorted by lower x) starts
          active[k] = active.back(), active.pop_back();
          continue;
        }
        if (meet(ba, bb)) {
          const int t = triangle_pair(A, ia, B, active[k]);
          if (t == 1) return FilterVerdict::overlap;
          if (t == 2) unknown = true;
        }
        ++k;
      }
    }
    if (unknown) return FilterVerdict::unknown;
  }
  // The surfaces are disjoint: each component lies wholly inside or outside the other solid.
  if (components_outside(a, fa, fb.box) && components_outside(b, fb, fa.box)) return FilterVerdict::separate;
  return FilterVerdict::unknown;
}

}  // namespace packoracle::detail3d
