// `certify3d`: exact certification of a 3D stone packing (issue #4; docs/certify3d.md).
#include "packoracle/certify3d.hpp"

#include <algorithm>
#include <atomic>
#include <memory>
#include <exception>
#include <mutex>

#include "src/pack3d/drop3d.hpp"
#include "src/pack3d/pair_filter.hpp"
#include "src/pack3d/plane_cert.hpp"
#include "src/pack3d/solid_ops.hpp"
#include "packoracle/resource_limits.hpp"
#include "src/core/worker_threads.hpp"

namespace packoracle {

const char* to_string(PairRelation r) {
  switch (r) {
    case PairRelation::separate: return "separate";
    case PairRelation::touching: return "touching";
    case PairRelation::overlap: return "overlap";
    case PairRelation::unchecked: return "unchecked";
  }
  return "?";
}

const char* to_string(DropEvent e) {
  switch (e) {
    case DropEvent::floor: return "floor";
    case DropEvent::vertex_face: return "vertex-face";
    case DropEvent::face_vertex: return "face-vertex";
    case DropEvent::edge_edge: return "edge-edge";
    case DropEvent::overlap: return "overlap";
    case DropEvent::none: return "none";
  }
  return "?";
}

namespace {

// Runs f(i) for i in [0, n) on `jobs` threads. Results are written by index, so the output does not
// depend on the schedule; the exception of the smallest failing index is rethrown.
template <class F>
void parallel_for(std::size_t n, unsigned jobs, F&& f) {
  if (jobs <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::size_t failed_at = n;
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (i < failed_at) failed_at = i, failure = std::current_exception();
      }
    }
  };
  run_worker_threads(static_cast<int>(std::min<std::size_t>(jobs, n)), worker);
  if (failure) std::rethrow_exception(failure);
}

bool boxes_meet(const Box3& a, const Box3& b) {  // closed boxes
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
         a.min.z <= b.max.z && b.min.z <= a.max.z;
}
bool boxes_meet_xy(const Box3& a, const Box3& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}
Rational box_volume(const Box3& b) { return (b.max.x - b.min.x) * (b.max.y - b.min.y) * (b.max.z - b.min.z); }

Rational det(const Matrix3& r) {
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

}  // namespace

namespace {

// The corefinement path (docs/certify3d.md §pairs 1–5).
PairResult classify_exact(const Mesh& a, const Mesh& b) {
  PairResult r;
  const detail3d::SolidIntersection x = detail3d::intersect_solids(a, b);
  r.intersection_volume = x.volume;
  if (sgn(x.volume) > 0) {
    r.relation = PairRelation::overlap;
    if (!x.witness) throw Error(ErrorCode::internal, "overlap without a verified witness point");
    r.witness = x.witness;
  } else {
    r.relation = x.surfaces_meet ? PairRelation::touching : PairRelation::separate;
  }
  return r;
}

// Issue #12 (§pairs 0b): the same exact point set (equal exact vertices give equal outward boxes, so
// the box test only skips the sort).
bool identical_copies(const Mesh& a, const detail3d::FilterMesh& fa, const Mesh& b, const detail3d::FilterMesh& fb) {
  return fa.box == fb.box && detail3d::same_solid(a, b);
}

// Identical copies overlap by exactly the solid's volume; the witness is a constructed interior
// point, re-verified by both exact classifiers.
std::optional<PairResult> identical_pair(const Mesh& a, const detail3d::FilterMesh& fa, const Mesh& b,
                                         const detail3d::FilterMesh& fb) {
  if (!identical_copies(a, fa, b, fb)) return std::nullopt;
  const std::optional<Point3> w = detail3d::interior_point(a);
  if (!w) return std::nullopt;
  if (detail3d::ExactSolid(a).side(*w) != 1 || detail3d::ExactSolid(b).side(*w) != 1)
    throw Error(ErrorCode::internal, "constructed witness of identical copies is not strictly inside both");
  PairResult r;
  r.relation = PairRelation::overlap;
  r.intersection_volume = mesh_volume(a);
  r.witness = w;
  return r;
}

// Issue #12 (§pairs 0c): a separating face plane proves the interiors disjoint; the closed solids
// then meet iff their parts on that plane meet.
std::optional<PairRelation> plane_pair(const Mesh& a, const detail3d::FilterMesh& fa, const Mesh& b,
                                       const detail3d::FilterMesh& fb) {
  const auto p = detail3d::separating_plane(a, fa, b, fb);
  if (!p) return std::nullopt;
  return detail3d::meet_on_plane(a, fa, b, fb, *p) ? PairRelation::touching : PairRelation::separate;
}

// The filter's verdict, then the exact shortcuts, then corefinement.
PairResult classify_filtered(const Mesh& a, const detail3d::FilterMesh& fa, const Mesh& b, const detail3d::FilterMesh& fb,
                             detail3d::FilterVerdict v) {
  PairResult r;
  r.intersection_volume = 0;
  if (v == detail3d::FilterVerdict::separate) return r;  // separate, volume 0, no witness
  if (auto x = identical_pair(a, fa, b, fb)) return *x;
  if (v == detail3d::FilterVerdict::unknown)
    if (auto rel = plane_pair(a, fa, b, fb)) {
      r.relation = *rel;
      return r;
    }
  return classify_exact(a, b);
}

}  // namespace

PairResult classify_pair(const Mesh& a, const Mesh& b) {
  return classify_filtered(a, detail3d::filter_mesh(a), b, detail3d::filter_mesh(b), detail3d::FilterVerdict::unknown);
}

PairRelation pair_relation(const Mesh& a, const Mesh& b) {
  const detail3d::FilterMesh fa = detail3d::filter_mesh(a), fb = detail3d::filter_mesh(b);
  switch (detail3d::filter_pair(a, fa, b, fb)) {
    case detail3d::FilterVerdict::separate: return PairRelation::separate;
    case detail3d::FilterVerdict::overlap: return PairRelation::overlap;
    case detail3d::FilterVerdict::unknown: break;
  }
  if (identical_copies(a, fa, b, fb)) return PairRelation::overlap;
  if (auto rel = plane_pair(a, fa, b, fb)) return *rel;
  return classify_exact(a, b).relation;
}

std::optional<DropHit> drop_against(const Mesh& moving, const Mesh& obstacle, bool obstacle_is_complement,
                                    const std::optional<Rational>& stop_at) {
  const detail3d::MeshView a(moving), b(obstacle);
  return detail3d::drop_time(a, b, obstacle_is_complement, stop_at);
}

Certify3dReport certify3d(const Scene& scene, const Certify3dOptions& options) {
  const unsigned jobs = std::max(1u, options.jobs);
  const std::size_t n = scene.stones.size();
  Certify3dReport rep;
  rep.numbers = scene.numbers;
  rep.container_is_mesh = scene.container_kind == Scene::ContainerKind::mesh;
  rep.container_mesh = scene.container_text;
  rep.container_box = scene.box;
  rep.stones.resize(n);

  // 1. Each distinct mesh file is checked once (part A's exact mesh check).
  std::vector<MeshReport> mesh_reports(scene.meshes.size());
  parallel_for(scene.meshes.size(), jobs, [&](std::size_t i) { mesh_reports[i] = check_mesh(scene.meshes[i]); });

  // 2. Per stone: validity, exact volume, bbox, containment.
  const bool mesh_container = scene.container_kind == Scene::ContainerKind::mesh;
  parallel_for(n, jobs, [&](std::size_t i) {
    const SceneStone& st = scene.stones[i];
    StoneResult& s = rep.stones[i];
    s.id = st.id;
    s.id_is_number = st.id_is_number;
    s.mesh = st.mesh_text;
    const MeshReport& mr = mesh_reports[st.mesh_index];
    s.rigid = st.pose.rigid;
    s.orthonormality_deviation = st.pose.orthonormality_deviation;
    s.det_minus_one = st.pose.det_minus_one;
    s.volume = mesh_volume(st.placed);
    s.bbox = bounding_box(st.placed);
    // A linear map with det ≤ 0 turns a valid solid inside out or flat: not a valid placed solid.
    s.mesh_valid = mr.valid && sgn(det(st.pose.rotation)) > 0;
    if (!mr.valid) s.mesh_error = mr.error;
    else if (!s.mesh_valid)
      s.mesh_error = Error(ErrorCode::mesh_inward_orientation, "pose matrix has det <= 0", static_cast<long>(i));
    if (!mesh_container) {
      s.inside = scene.box.min.x <= s.bbox.min.x && s.bbox.max.x <= scene.box.max.x && scene.box.min.y <= s.bbox.min.y &&
                 s.bbox.max.y <= scene.box.max.y && scene.box.min.z <= s.bbox.min.z && s.bbox.max.z <= scene.box.max.z;
    } else if (s.mesh_valid) {
      // Inside the closed container C ⟺ vol(S ∩ C) = vol(S) (exact corefinement, §containment).
      s.inside = detail3d::intersect_solids(st.placed, scene.container_mesh, false).volume == s.volume;
    }
  });

  // 3. Pairs whose closed bounding boxes meet (box broad phase), classified exactly.
  std::vector<std::pair<std::size_t, std::size_t>> cand;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (boxes_meet(rep.stones[i].bbox, rep.stones[j].bbox)) cand.emplace_back(i, j);
  rep.pairs.resize(cand.size());
  // Issue #12: the float filter proves most "separate" pairs (volume 0, no witness, as the exact
  // path gives); every other pair is classified exactly.
  std::vector<detail3d::FilterMesh> fmesh(n);
  parallel_for(n, jobs, [&](std::size_t i) {
    if (rep.stones[i].mesh_valid) fmesh[i] = detail3d::filter_mesh(scene.stones[i].placed);
  });
  parallel_for(cand.size(), jobs, [&](std::size_t k) {
    limits::checkpoint();  // issue #13: per-input budget
    const auto [i, j] = cand[k];
    PairResult r;
    if (rep.stones[i].mesh_valid && rep.stones[j].mesh_valid) {
      const Mesh &a = scene.stones[i].placed, &b = scene.stones[j].placed;
      r = classify_filtered(a, fmesh[i], b, fmesh[j], detail3d::filter_pair(a, fmesh[i], b, fmesh[j]));
    } else {
      r.relation = PairRelation::unchecked;
    }
    r.a = i, r.b = j;
    rep.pairs[k] = std::move(r);
  });
  rep.pairs_checked = rep.pairs.size();
  std::vector<std::optional<std::size_t>> overlapped_by(n);
  for (const PairResult& p : rep.pairs)
    if (p.relation == PairRelation::overlap) {
      if (!overlapped_by[p.a]) overlapped_by[p.a] = p.b;
      if (!overlapped_by[p.b]) overlapped_by[p.b] = p.a;
    }

  // 4. Drop distances (exact contact events, §drop).
  std::vector<std::unique_ptr<detail3d::MeshView>> views(n);
  parallel_for(n, jobs, [&](std::size_t i) {
    if (rep.stones[i].mesh_valid) views[i] = std::make_unique<detail3d::MeshView>(scene.stones[i].placed);
  });
  std::unique_ptr<detail3d::MeshView> container_view;
  if (mesh_container) container_view = std::make_unique<detail3d::MeshView>(scene.container_mesh);
  parallel_for(n, jobs, [&](std::size_t i) {
    StoneResult& s = rep.stones[i];
    if (!s.mesh_valid) return;  // no drop for an invalid solid (reported null)
    if (overlapped_by[i]) {
      s.drop_distance = Rational(0), s.drop_event = DropEvent::overlap, s.drop_against = overlapped_by[i];
      return;
    }
    std::optional<Rational> best;
    if (!mesh_container) {
      const Rational tf = s.bbox.min.z - scene.box.min.z;  // the floor z = box min z
      best = sgn(tf) > 0 ? tf : Rational(0);
      s.drop_event = DropEvent::floor;
    } else if (!s.inside) {
      s.drop_distance = Rational(0), s.drop_event = DropEvent::overlap, s.drop_against_container = true;
      return;
    } else if (auto h = detail3d::drop_time(*views[i], *container_view, true, std::nullopt)) {
      best = h->t, s.drop_event = h->event, s.drop_against_container = true;
    }
    // Obstacles: valid stones whose xy boxes meet and that reach below the stone's top, nearest first.
    std::vector<std::pair<Rational, std::size_t>> obstacles;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || !rep.stones[j].mesh_valid) continue;
      const Box3 &a = s.bbox, &b = rep.stones[j].bbox;
      if (!boxes_meet_xy(a, b) || b.min.z > a.max.z) continue;
      obstacles.emplace_back(a.min.z - b.max.z, j);  // lower bound of any contact time
    }
    std::sort(obstacles.begin(), obstacles.end());
    for (const auto& [lower, j] : obstacles) {
      limits::checkpoint();  // issue #13: per-input budget
      if (best && lower >= *best) break;  // cannot beat the current first contact (ties keep the earlier)
      if (auto h = detail3d::drop_time(*views[i], *views[j], false, best)) {
        if (!best || h->t < *best) {
          best = h->t, s.drop_event = h->event, s.drop_against = j, s.drop_against_container = false;
        }
      }
    }
    s.drop_distance = best;
    if (!best) s.drop_event = DropEvent::none;
  });

  // 5. Metrics (§metrics): floor = container min z; H = max z of all placed vertices − floor z.
  Metrics& m = rep.metrics;
  const Box3& cb = scene.box;
  m.floor_area = (cb.max.x - cb.min.x) * (cb.max.y - cb.min.y);
  m.container_volume = mesh_container ? mesh_volume(scene.container_mesh) : box_volume(cb);
  m.volume_sum = 0, m.bbox_volume_sum = 0;
  std::optional<Rational> top;
  for (const StoneResult& s : rep.stones) {
    m.volume_sum += s.volume;
    m.bbox_volume_sum += box_volume(s.bbox);
    if (!top || s.bbox.max.z > *top) top = s.bbox.max.z;
  }
  m.used_height = top ? Rational(*top - cb.min.z) : Rational(0);
  if (sgn(m.used_height) > 0 && sgn(m.floor_area) > 0) {
    m.rho_honest = m.volume_sum / (m.floor_area * m.used_height);
    m.rho_bbox = m.bbox_volume_sum / (m.floor_area * m.used_height);
  }
  if (sgn(m.container_volume) != 0) m.rho_container = m.volume_sum / m.container_volume;

  rep.feasible = true;
  for (const StoneResult& s : rep.stones) rep.feasible = rep.feasible && s.mesh_valid && s.rigid && s.inside;
  for (const PairResult& p : rep.pairs)
    rep.feasible = rep.feasible && p.relation != PairRelation::overlap && p.relation != PairRelation::unchecked;
  Certify3dCounts& c = rep.counts;
  c.stones = rep.stones.size();
  c.pairs_checked = rep.pairs.size();
  for (const PairResult& p : rep.pairs)
    c.overlapping_pairs += p.relation == PairRelation::overlap, c.touching_pairs += p.relation == PairRelation::touching;
  for (const StoneResult& st : rep.stones) c.outside += !st.inside, c.invalid += !st.mesh_valid, c.not_rigid += !st.rigid;
  return rep;
}

}  // namespace packoracle
