// Floating-point filter for mesh-check's triangle-pair tests (issue #12; proofs:
// docs/filtered_kernel.md §10). Each rule answers miss / hit only from fk signs certified by their
// bounds; anything else is kUnknown and selfx_cgal.cpp decides it exactly (Epeck).
#include "src/geom3d/selfx_filter.hpp"

#include <cmath>

namespace packoracle::selfx {
namespace {

bool certified(int s) { return s == 1 || s == -1; }

// §10.2: conv P and conv Q (|P|, |Q| ∈ {2, 3}, projected points) certified disjoint: the line
// through an edge of one has that polygon's other vertices strictly on one side and all of the
// other's strictly on the other side.
bool separated_one_way(const fk::FPoint* p, int np, const fk::FPoint* q, int nq) {
  const int ne = np == 3 ? 3 : 1;
  for (int i = 0; i < ne; ++i) {
    const fk::FPoint &a = p[i], &b = p[(i + 1) % np];
    int s = 0;  // side of P's third vertex (0 for a segment: Q need only be on one side)
    if (np == 3) {
      s = fk::orient(a, b, p[(i + 2) % 3]);
      if (!certified(s)) continue;
    }
    int want = -s;
    bool ok = true;
    for (int j = 0; j < nq && ok; ++j) {
      const int o = fk::orient(a, b, q[j]);
      if (!certified(o)) ok = false;
      else if (want == 0) want = o;
      else ok = o == want;
    }
    if (ok) return true;
  }
  return false;
}

bool separated_2d(const fk::FVec3* const* p, int np, const fk::FVec3* const* q, int nq, int axis) {
  fk::FPoint pp[3], qq[3];
  for (int i = 0; i < np; ++i) pp[i] = fk::project(*p[i], axis);
  for (int i = 0; i < nq; ++i) qq[i] = fk::project(*q[i], axis);
  return separated_one_way(pp, np, qq, nq) || separated_one_way(qq, nq, pp, np);
}

// §10.3: closed segment pq against the closed triangle t = (a, b, c); sp, sq = sides of p, q
// relative to t's plane (fk::side, possibly kUnknown).
Answer segment_triangle(const Images& im, const Face& t, std::size_t ft, const fk::FVec3& p, const fk::FVec3& q,
                        int sp, int sq) {
  const fk::FVec3 &a = im.v[t[0]], &b = im.v[t[1]], &c = im.v[t[2]];
  if (certified(sp) && sp == sq) return Answer::miss;  // both strictly on one side of the plane
  if (certified(sp) && certified(sq)) {
    // pq crosses the plane at one point of the open segment: it is in t iff the three
    // orientations of the line pq against t's edges have one sign (zeros allowed)
    const int o1 = fk::orient3(p, q, a, b), o2 = fk::orient3(p, q, b, c), o3 = fk::orient3(p, q, c, a);
    if ((certified(o1) && certified(o2) && o1 != o2) || (certified(o2) && certified(o3) && o2 != o3) ||
        (certified(o1) && certified(o3) && o1 != o3))
      return Answer::miss;
    if (certified(o1) && o1 == o2 && o2 == o3) return Answer::hit;
  }
  const fk::FVec3* tp[3] = {&a, &b, &c};
  const fk::FVec3* sp2[2] = {&p, &q};
  if (separated_2d(tp, 3, sp2, 2, im.axis[ft])) return Answer::miss;
  return Answer::unknown;
}

Answer combine(Answer x, Answer y) {
  if (x == Answer::hit || y == Answer::hit) return Answer::hit;
  if (x == Answer::miss && y == Answer::miss) return Answer::miss;
  return Answer::unknown;
}

int side(const Images& im, const Face& t, std::size_t ft, const fk::FVec3& p) {
  return fk::side(im.normal[ft], im.v[t[0]], p);
}

// §10.4: shared edge uv, apexes c (of a) and d (of b): intersecting iff coplanar and c, d strictly
// on the same side of uv.
Answer edge_neighbours(const Images& im, const Face& a, const Face& b, std::size_t fa) {
  int ca = 0, cb = 0;
  for (int i = 0; i < 3; ++i) {
    if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) ca = i;
    if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) cb = i;
  }
  const fk::FVec3& d = im.v[b[cb]];
  if (certified(side(im, a, fa, d))) return Answer::miss;  // not coplanar
  const int axis = im.axis[fa];
  const fk::FPoint u = fk::project(im.v[a[(ca + 1) % 3]], axis), v = fk::project(im.v[a[(ca + 2) % 3]], axis);
  const int sc = fk::orient(u, v, fk::project(im.v[a[ca]], axis));
  const int sd = fk::orient(u, v, fk::project(d, axis));
  if (certified(sc) && certified(sd) && sc != sd) return Answer::miss;  // opposite sides (if coplanar)
  return Answer::unknown;
}

// §10.3: shared vertex s; a = (s, a1, a2), b = (s, b1, b2): intersecting iff b1b2 meets a or a1a2 meets b.
Answer vertex_neighbours(const Images& im, const Face& a, const Face& b, std::size_t fa, std::size_t fb, int ia,
                         int ib) {
  const fk::FVec3 &a1 = im.v[a[(ia + 1) % 3]], &a2 = im.v[a[(ia + 2) % 3]];
  const fk::FVec3 &b1 = im.v[b[(ib + 1) % 3]], &b2 = im.v[b[(ib + 2) % 3]];
  const Answer x = segment_triangle(im, a, fa, b1, b2, side(im, a, fa, b1), side(im, a, fa, b2));
  if (x == Answer::hit) return x;
  return combine(x, segment_triangle(im, b, fb, a1, a2, side(im, b, fb, a1), side(im, b, fb, a2)));
}

// §10.5: two triangles sharing no vertex index: intersecting iff the closed triangles meet.
Answer disjoint_indices(const Images& im, const Face& a, const Face& b, std::size_t fa, std::size_t fb) {
  const fk::FVec3* pa[3] = {&im.v[a[0]], &im.v[a[1]], &im.v[a[2]]};
  const fk::FVec3* pb[3] = {&im.v[b[0]], &im.v[b[1]], &im.v[b[2]]};
  int sb[3], sa[3];  // sides of b's corners w.r.t. a's plane, and of a's w.r.t. b's plane
  for (int i = 0; i < 3; ++i) sb[i] = side(im, a, fa, *pb[i]), sa[i] = side(im, b, fb, *pa[i]);
  auto one_side = [](const int* s) { return certified(s[0]) && s[0] == s[1] && s[1] == s[2]; };
  if (one_side(sb) || one_side(sa)) return Answer::miss;
  if (separated_2d(pa, 3, pb, 3, im.axis[fa])) return Answer::miss;
  if (im.axis[fb] != im.axis[fa] && separated_2d(pa, 3, pb, 3, im.axis[fb])) return Answer::miss;
  // not coplanar (a corner of b certified off a's plane): the triangles meet iff an edge of one
  // meets the other
  auto any = [](const int* s) { return certified(s[0]) || certified(s[1]) || certified(s[2]); };
  if (!any(sb) && !any(sa)) return Answer::unknown;
  Answer all = Answer::miss;
  for (int i = 0; i < 3 && all != Answer::hit; ++i) {
    const int j = (i + 1) % 3;
    all = combine(all, segment_triangle(im, b, fb, *pa[i], *pa[j], sa[i], sa[j]));
    if (all != Answer::hit) all = combine(all, segment_triangle(im, a, fa, *pb[i], *pb[j], sb[i], sb[j]));
  }
  return all;
}
}  // namespace

Images images(const Mesh& m) {
  Images im;
  im.v.reserve(m.vertices.size());
  for (const Point3& p : m.vertices) im.v.push_back({fk::approx(p.x), fk::approx(p.y), fk::approx(p.z)});
  im.normal.reserve(m.faces.size());
  im.axis.reserve(m.faces.size());
  for (const auto& t : m.faces) {
    const fk::FVec3& a = im.v[t[0]];
    const fk::FVec3 n = fk::cross(fk::sub(im.v[t[1]], a), fk::sub(im.v[t[2]], a));
    im.normal.push_back(n);
    const double ax = std::fabs(n.x.x), ay = std::fabs(n.y.x), az = std::fabs(n.z.x);
    im.axis.push_back(static_cast<std::int8_t>(ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2));
  }
  return im;
}

bool maybe_collinear(const Images& im, std::size_t f) {
  const fk::FVec3& n = im.normal[f];
  return !certified(fk::sign(n.x)) && !certified(fk::sign(n.y)) && !certified(fk::sign(n.z));
}

Answer pair(const Images& im, const Mesh& m, std::size_t fa, std::size_t fb, int shared, int ia, int ib) {
  const Face &a = m.faces[fa], &b = m.faces[fb];
  if (shared == 2) return edge_neighbours(im, a, b, fa);
  if (shared == 1) return vertex_neighbours(im, a, b, fa, fb, ia, ib);
  if (shared == 0) return disjoint_indices(im, a, b, fa, fb);
  return Answer::unknown;
}

}  // namespace packoracle::selfx
