// fuzz_certify3d — certify3d on small decoded scenes (§2, issue #4, #13): a box container and 2–4
// box stones (a×b×c lattice sizes) with lattice / half translations and a quaternion from
// {identity, 90° about z, 90° about x, 180° about y} or (rarely) a non-axis rational one. The harness
// poses each box itself (its own quaternion formula), so for axis poses a stone is exactly an
// interval box. Invariants: for two axis-posed stones the pair relation, the exact intersection
// volume (product of interval overlaps) and its presence in `pairs` agree with interval arithmetic;
// every overlap witness is strictly inside both posed boxes (exact plane tests: boxes are convex);
// `inside` equals box containment; volumes are a·b·c; feasible implies no overlap and all inside.
#include <algorithm>
#include <array>

#include "fuzz/mesh_verify.hpp"
#include "packoracle/certify3d.hpp"

using namespace packoracle;

namespace {
const Rational& min(const Rational& a, const Rational& b) { return b < a ? b : a; }
const Rational& max(const Rational& a, const Rational& b) { return a < b ? b : a; }
using F = std::array<uint32_t, 3>;
const F kCube[12] = {F{0, 2, 1}, F{1, 2, 3}, F{4, 5, 6}, F{5, 7, 6}, F{0, 1, 4}, F{1, 5, 4},
                     F{2, 6, 3}, F{3, 6, 7}, F{0, 4, 2}, F{2, 4, 6}, F{1, 3, 5}, F{3, 7, 5}};

Mesh box_mesh(const Rational& a, const Rational& b, const Rational& c) {
  Mesh m;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) m.vertices.push_back({x ? a : Rational(0), y ? b : Rational(0), z ? c : Rational(0)});
  for (const F& f : kCube) m.faces.push_back(f);
  return m;
}

// R(q) = M(q)/|q|², written out here (not quaternion_to_matrix) so the oracle is independent
Matrix3 rotation_of(const std::array<Rational, 4>& q) {
  const Rational &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  const Rational n = w * w + x * x + y * y + z * z;
  Matrix3 r = {{{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}}};
  for (auto& row : r)
    for (auto& e : row) e /= n;
  return r;
}

struct Posed {
  std::vector<Point3> corners;  // harness-posed vertices (same order as box_mesh)
  bool axis = false;            // R is a signed permutation: the solid is its bounding box
  Point3 lo, hi;
};

bool strictly_inside(const Posed& p, const Point3& w) {
  for (const F& f : kCube)
    if (fuzz::det3(p.corners[f[1]], p.corners[f[2]], w, p.corners[f[0]]) >= 0) return false;
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    Scene s;
    s.container_kind = Scene::ContainerKind::box;
    s.box.min = {0, 0, 0};
    s.box.max = {Rational(in.range(2, 6)), Rational(in.range(2, 6)), Rational(in.range(2, 6))};
    const int n = static_cast<int>(in.range(2, 4));
    std::vector<Posed> boxes;
    std::vector<Rational> vol;
    const std::array<Rational, 4> quats[5] = {{1, 0, 0, 0}, {1, 0, 0, 1}, {1, 1, 0, 0}, {0, 0, 1, 0}, {2, 1, 1, 0}};
    for (int i = 0; i < n; ++i) {
      const Rational a(in.range(1, 3)), b(in.range(1, 3)), c(in.range(1, 3));
      s.meshes.push_back(box_mesh(a, b, c));
      s.mesh_paths.push_back("box" + std::to_string(i));
      vol.push_back(a * b * c);
      SceneStone st;
      st.id = std::to_string(i);
      st.mesh_path = st.mesh_text = s.mesh_paths.back();
      st.mesh_index = static_cast<size_t>(i);
      const uint8_t qi = in.byte() % 16;
      const int q = qi < 12 ? qi % 4 : (qi < 15 ? 0 : 4);
      st.pose.kind = Pose::Kind::quaternion;
      st.pose.quaternion = quats[q];
      st.pose.rotation = quaternion_to_matrix(quats[q][0], quats[q][1], quats[q][2], quats[q][3]);
      st.pose.translation = {in.coord(4), in.coord(4), in.coord(4)};
      for (Rational* t : {&st.pose.translation.x, &st.pose.translation.y, &st.pose.translation.z})
        if (in.byte() % 4 == 0) *t -= 1;
      assess_rigidity(st.pose);
      st.placed = posed(s.meshes[i], st.pose);
      Posed p;
      const Matrix3 r = rotation_of(quats[q]);
      const Point3& t = st.pose.translation;
      for (const Point3& v : s.meshes[i].vertices)
        p.corners.push_back({r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z + t.x, r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z + t.y,
                             r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z + t.z});
      p.axis = q < 4;
      p.lo = p.hi = p.corners[0];
      for (const Point3& v : p.corners) {
        p.lo = {min(p.lo.x, v.x), min(p.lo.y, v.y), min(p.lo.z, v.z)};
        p.hi = {max(p.hi.x, v.x), max(p.hi.y, v.y), max(p.hi.z, v.z)};
      }
      boxes.push_back(p);
      s.stones.push_back(std::move(st));
    }
    const Certify3dReport rep = certify3d(s);
    FUZZ_CHECK(rep.stones.size() == static_cast<size_t>(n), "one result per stone");
    bool any_overlap = false, all_inside = true;
    for (int i = 0; i < n; ++i) {
      FUZZ_CHECK(rep.stones[i].mesh_valid && rep.stones[i].volume == vol[i], "box stone: valid, volume a·b·c");
      if (boxes[i].axis) {
        const Posed& p = boxes[i];
        const bool in_box = s.box.min.x <= p.lo.x && p.hi.x <= s.box.max.x && s.box.min.y <= p.lo.y && p.hi.y <= s.box.max.y &&
                            s.box.min.z <= p.lo.z && p.hi.z <= s.box.max.z;
        FUZZ_CHECK(rep.stones[i].inside == in_box, "inside differs from box containment");
      }
      all_inside = all_inside && rep.stones[i].inside;
    }
    for (const PairResult& pr : rep.pairs) {
      if (pr.relation == PairRelation::overlap) {
        any_overlap = true;
        FUZZ_CHECK(pr.witness && strictly_inside(boxes[pr.a], *pr.witness) && strictly_inside(boxes[pr.b], *pr.witness),
                   "overlap witness not strictly inside both stones");
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (!boxes[i].axis || !boxes[j].axis) continue;
        const Posed &p = boxes[i], &q = boxes[j];
        const Rational dx = min(p.hi.x, q.hi.x) - max(p.lo.x, q.lo.x), dy = min(p.hi.y, q.hi.y) - max(p.lo.y, q.lo.y),
                       dz = min(p.hi.z, q.hi.z) - max(p.lo.z, q.lo.z);
        const bool meet = dx >= 0 && dy >= 0 && dz >= 0, overlap = dx > 0 && dy > 0 && dz > 0;
        const PairResult* found = nullptr;
        for (const PairResult& pr : rep.pairs)
          if (pr.a == static_cast<size_t>(i) && pr.b == static_cast<size_t>(j)) found = &pr;
        FUZZ_CHECK(meet == (found != nullptr), "pairs lists exactly the pairs whose closed boxes meet");
        if (!found) continue;
        FUZZ_CHECK((found->relation == PairRelation::overlap) == overlap, "overlap relation differs from intervals");
        FUZZ_CHECK((found->relation == PairRelation::touching) == (meet && !overlap), "touching relation differs from intervals");
        FUZZ_CHECK(found->intersection_volume == (overlap ? dx * dy * dz : Rational(0)), "intersection volume differs");
      }
    if (rep.feasible) FUZZ_CHECK(!any_overlap && all_inside, "feasible with an overlap or a stone outside");
  });
}
