// `settle`: the exact drop-to-contact fixpoint (issue #10, §2.6; docs/stability.md §settle).
// Translation only: each stone moves straight down by its exact drop distance (drop3d.cpp) against
// the floor / container and every other stone at its current pose; rounds repeat until one moves
// nothing. A stone overlapping another at the start is never moved (the overlap is reported).
#include <algorithm>
#include <memory>
#include <numeric>

#include "packoracle/certify3d.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/settle3d.hpp"
#include "src/pack3d/contact3d.hpp"
#include "src/pack3d/drop3d.hpp"

namespace packoracle {
namespace {

bool boxes_meet(const Box3& a, const Box3& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
         a.min.z <= b.max.z && b.min.z <= a.max.z;
}
bool boxes_meet_xy(const Box3& a, const Box3& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

struct State {
  Scene& scene;
  std::vector<Box3> box;
  std::vector<std::unique_ptr<detail3d::MeshView>> view;
  std::unique_ptr<detail3d::MeshView> container;
};

// Exact drop distance of stone i against everything at the current poses (nullopt: falls forever).
std::optional<Rational> drop_of(State& s, std::size_t i) {
  const Scene& sc = s.scene;
  std::optional<Rational> best;
  if (sc.container_kind == Scene::ContainerKind::box) {
    const Rational tf = s.box[i].min.z - sc.box.min.z;
    best = sgn(tf) > 0 ? tf : Rational(0);
  } else if (auto h = detail3d::drop_time(*s.view[i], *s.container, true, std::nullopt)) {
    best = h->t;
  }
  std::vector<std::pair<Rational, std::size_t>> obstacles;  // nearest first (certify3d's order)
  for (std::size_t j = 0; j < sc.stones.size(); ++j) {
    if (j == i) continue;
    const Box3 &a = s.box[i], &b = s.box[j];
    if (!boxes_meet_xy(a, b) || b.min.z > a.max.z) continue;
    obstacles.emplace_back(a.min.z - b.max.z, j);
  }
  std::sort(obstacles.begin(), obstacles.end());
  for (const auto& [lower, j] : obstacles) {
    if (best && lower >= *best) break;
    if (auto h = detail3d::drop_time(*s.view[i], *s.view[j], false, best))
      if (!best || h->t < *best) best = h->t;
  }
  return best;
}

void move_down(State& s, std::size_t i, const Rational& d) {
  SceneStone& st = s.scene.stones[i];
  st.pose.translation.z -= d;
  for (Point3& v : st.placed.vertices) v.z -= d;
  s.box[i].min.z -= d, s.box[i].max.z -= d;
  s.view[i] = std::make_unique<detail3d::MeshView>(st.placed);
}

}  // namespace

SettleReport settle(Scene& scene, const SettleOptions& options) {
  const std::size_t n = scene.stones.size();
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshReport r = check_mesh(scene.meshes[m]);
    if (!r.valid) {
      for (std::size_t i = 0; i < n; ++i)
        if (scene.stones[i].mesh_index == m)
          throw Error(r.error->code(), "stone '" + scene.stones[i].id + "': " + r.error->message(), static_cast<long>(i));
    }
  }
  State s{scene, {}, {}, {}};
  SettleReport rep;
  rep.stones.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (sgn(determinant(scene.stones[i].pose.rotation)) <= 0)
      throw Error(ErrorCode::invalid_argument, "stone '" + scene.stones[i].id + "': pose has det <= 0", static_cast<long>(i));
    s.box.push_back(bounding_box(scene.stones[i].placed));
    s.view.push_back(std::make_unique<detail3d::MeshView>(scene.stones[i].placed));
    rep.stones[i].id = scene.stones[i].id;
    rep.stones[i].drop = 0;
  }
  if (scene.container_kind == Scene::ContainerKind::mesh) s.container = std::make_unique<detail3d::MeshView>(scene.container_mesh);
  // Overlaps at the start (exact): those stones stay where they are.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (boxes_meet(s.box[i], s.box[j]) &&
          classify_pair(scene.stones[i].placed, scene.stones[j].placed).relation == PairRelation::overlap) {
        rep.overlaps_at_start.emplace_back(i, j);
        if (!rep.stones[i].overlapping) rep.stones[i].overlapping = j;
        if (!rep.stones[j].overlapping) rep.stones[j].overlapping = i;
      }
  std::vector<std::size_t> order(n);
  for (;;) {
    std::iota(order.begin(), order.end(), std::size_t(0));
    if (options.order == SettleOrder::lowest_first)
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.box[a].min.z < s.box[b].min.z; });
    std::size_t moved = 0;
    for (std::size_t i : order) {
      SettleStone& st = rep.stones[i];
      if (st.overlapping) continue;
      st.final_drop = drop_of(s, i);
      if (st.final_drop && sgn(*st.final_drop) > 0) {
        move_down(s, i, *st.final_drop);
        st.drop += *st.final_drop;
        ++moved;
      }
    }
    ++rep.rounds;
    rep.moved_per_round.push_back(moved);
    if (moved == 0) {
      rep.fixpoint = true;
      for (const SettleStone& st : rep.stones)
        if (!st.overlapping && (!st.final_drop || sgn(*st.final_drop) != 0)) rep.fixpoint = false;
      break;
    }
    if (rep.rounds >= options.max_rounds) break;
  }
  for (std::size_t i = 0; i < n; ++i) rep.stones[i].translation = scene.stones[i].pose.translation;
  std::vector<std::unique_ptr<detail3d::MeshView>> views(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!rep.stones[i].overlapping) views[i] = std::move(s.view[i]);
  rep.contacts = detail3d::scene_contacts_views(scene, views);
  return rep;
}

}  // namespace packoracle
