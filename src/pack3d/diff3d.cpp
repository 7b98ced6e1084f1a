// `diff3d`: exact judgement of a physics peer's settled scene (issue #10; docs/stability.md §diff3d).
// Volumes and drops are certify3d's (exact); pose differences are exact rational differences.
#include "packoracle/diff3d.hpp"

#include <map>

namespace packoracle {

namespace {

Rational max_abs(const Rational& a, const Rational& b) { return abs(a) > b ? Rational(abs(a)) : b; }

// The L∞ difference of the two poses over the stone: max over its vertices (an affine map's
// difference is largest at a vertex of the convex hull, so this is the max over the whole solid).
Diff3dPose pose_diff(const Mesh& mesh, const Pose& p, const Pose& r) {
  Diff3dPose d;
  d.translation_delta = {p.translation.x - r.translation.x, p.translation.y - r.translation.y, p.translation.z - r.translation.z};
  d.rotation_delta_max = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d.rotation_delta_max = max_abs(p.rotation[i][j] - r.rotation[i][j], d.rotation_delta_max);
  d.displacement_max = 0;
  for (const Point3& v : mesh.vertices) {
    const Point3 a = apply(p, v), b = apply(r, v);
    d.displacement_max = max_abs(a.x - b.x, d.displacement_max);
    d.displacement_max = max_abs(a.y - b.y, d.displacement_max);
    d.displacement_max = max_abs(a.z - b.z, d.displacement_max);
  }
  return d;
}

void compare(Diff3dReport& rep, const Scene& peer, const Scene& ref) {
  rep.has_reference = true;
  std::map<std::string, std::size_t> ref_by_id, peer_by_id;
  for (std::size_t i = 0; i < ref.stones.size(); ++i) ref_by_id.emplace(ref.stones[i].id, i);
  for (std::size_t i = 0; i < peer.stones.size(); ++i) peer_by_id.emplace(peer.stones[i].id, i);
  rep.translation_delta_max = 0, rep.displacement_max = 0;
  bool identical = ref.stones.size() == peer.stones.size();
  for (std::size_t i = 0; i < peer.stones.size(); ++i) {
    auto it = ref_by_id.find(peer.stones[i].id);
    if (it == ref_by_id.end()) {
      rep.missing_in_reference.push_back(peer.stones[i].id), identical = false;
      continue;
    }
    const SceneStone& ps = peer.stones[i];
    const SceneStone& rs = ref.stones[it->second];
    Diff3dPose d = pose_diff(peer.meshes[ps.mesh_index], ps.pose, rs.pose);
    d.reference_index = it->second;
    d.same_mesh = ps.mesh_text == rs.mesh_text;
    const Point3& t = d.translation_delta;
    rep.translation_delta_max = max_abs(t.x, max_abs(t.y, max_abs(t.z, rep.translation_delta_max)));
    rep.displacement_max = max_abs(d.displacement_max, rep.displacement_max);
    if (sgn(d.displacement_max) != 0 || sgn(d.rotation_delta_max) != 0 || !d.same_mesh) identical = false;
    rep.stones[i].pose = std::move(d);
  }
  for (const SceneStone& s : ref.stones)
    if (!peer_by_id.count(s.id)) rep.missing_in_peer.push_back(s.id), identical = false;
  rep.poses_identical = identical;
}

}  // namespace

Diff3dReport diff3d(const Scene& peer, const Scene* reference, unsigned jobs) {
  const Certify3dReport c = certify3d(peer, {jobs});
  Diff3dReport rep;
  rep.stones.resize(c.stones.size());
  for (std::size_t i = 0; i < c.stones.size(); ++i) {
    const StoneResult& s = c.stones[i];
    Diff3dStone& d = rep.stones[i];
    d.id = s.id, d.valid = s.mesh_valid, d.inside = s.inside, d.rigid = s.rigid;
    d.drop = s.drop_distance, d.drop_event = s.drop_event, d.drop_against = s.drop_against;
    d.interpenetration = 0;
  }
  for (const PairResult& p : c.pairs) {
    if (p.relation != PairRelation::overlap) continue;
    ++rep.overlapping_pairs;
    rep.stones[p.a].overlaps.push_back({p.b, p.intersection_volume});
    rep.stones[p.b].overlaps.push_back({p.a, p.intersection_volume});
    rep.stones[p.a].interpenetration += p.intersection_volume;
    rep.stones[p.b].interpenetration += p.intersection_volume;
    rep.interpenetration_total += p.intersection_volume;
  }
  rep.interpenetration_max = 0, rep.drop_max = 0;
  for (const Diff3dStone& d : rep.stones) {
    if (!d.valid) ++rep.invalid;
    if (!d.inside) ++rep.outside;
    if (d.interpenetration > rep.interpenetration_max) rep.interpenetration_max = d.interpenetration;
    if (!d.valid) continue;
    if (!d.drop) ++rep.stones_falling;
    else if (sgn(*d.drop) > 0) ++rep.stones_with_drop, rep.drop_max = *d.drop > rep.drop_max ? *d.drop : rep.drop_max;
  }
  rep.at_rest = rep.invalid == 0 && rep.outside == 0 && rep.overlapping_pairs == 0 && rep.stones_with_drop == 0 &&
                rep.stones_falling == 0;
  if (reference) compare(rep, peer, *reference);
  return rep;
}

}  // namespace packoracle
