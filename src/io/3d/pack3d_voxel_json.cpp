// VoxelPackResult -> the `pack3d voxel` report (issue #11; docs/pack3d.md §pack3d voxel).
#include "packoracle/pack3d_voxel_json.hpp"

#include "packoracle/certify3d_json.hpp"
#include "packoracle/scene3d_json.hpp"

namespace packoracle {

namespace {

OrderedJson id_json(const std::string& id, bool is_number) { return is_number ? OrderedJson::parse(id) : OrderedJson(id); }
OrderedJson idx3(const std::array<long, 3>& a) { return OrderedJson::array({a[0], a[1], a[2]}); }
const char* turns_name(const Pose& p) {
  return p.kind == Pose::Kind::identity ? "identity" : p.kind == Pose::Kind::quaternion ? "quaternion" : "axis_turn";
}

OrderedJson stone_json(const VoxelStone& s) {
  OrderedJson o = OrderedJson::object();
  o["id"] = id_json(s.id, s.id_is_number);
  o["placed"] = s.placed;
  if (!s.placed) return o;
  o["orientation"] = s.orientation;
  o["anchor"] = idx3(s.anchor);
  o["voxels"] = s.voxels;
  o["placed_a_z"] = s.placed_a_z;
  o["relax_moves"] = s.relax_moves;
  o["no_deeper_anchor"] = s.no_deeper_anchor;
  o["voxel_pose"] = pose_json(s.voxel_pose);
  o["pose"] = pose_json(s.pose);
  return o;
}

}  // namespace

OrderedJson to_json(const VoxelPackResult& r) {
  OrderedJson doc = OrderedJson::object();
  doc["packer"] = "voxel";
  doc["numbers"] = to_string(r.scene.numbers);
  put_exact(doc, "voxel", r.voxel);
  doc["occupancy"] = to_string(r.occupancy);
  doc["grid_origin"] = OrderedJson::array({to_json(r.grid_origin.x), to_json(r.grid_origin.y), to_json(r.grid_origin.z)});
  doc["grid"] = idx3(r.grid);
  doc["container_blocked_voxels"] = r.container_blocked;
  OrderedJson ors = OrderedJson::array();
  for (std::size_t i = 0; i < r.orientations.size(); ++i) {
    OrderedJson o = pose_json(r.orientations[i]);
    o.erase("translation");
    o["kind"] = turns_name(r.orientations[i]);
    if (r.orientations[i].kind == Pose::Kind::quaternion) {
      const auto& q = r.orientations[i].quaternion;
      o["quaternion"] = OrderedJson::array({to_json(q[0]), to_json(q[1]), to_json(q[2]), to_json(q[3])});
    }
    ors.push_back(std::move(o));
  }
  doc["orientations"] = std::move(ors);
  OrderedJson order = OrderedJson::array();
  for (std::size_t i : r.order) order.push_back(id_json(r.stones[i].id, r.stones[i].id_is_number));
  doc["order"] = std::move(order);
  OrderedJson stones = OrderedJson::array(), unplaced = OrderedJson::array();
  for (const VoxelStone& s : r.stones) {
    stones.push_back(stone_json(s));
    if (!s.placed) unplaced.push_back(id_json(s.id, s.id_is_number));
  }
  doc["stones"] = std::move(stones);
  doc["placed"] = r.placed_count();
  doc["unplaced"] = std::move(unplaced);
  OrderedJson rx = OrderedJson::object();
  rx["rounds"] = r.relaxation.rounds;
  rx["fixpoint"] = r.relaxation.fixpoint;
  rx["max_dz_per_round"] = r.relaxation.max_dz_per_round;
  rx["moved_per_round"] = r.relaxation.moved_per_round;
  rx["certificate"] = "final round: every placed stone lifted and rechecked; no feasible anchor with a smaller a_z in any orientation";
  doc["relaxation"] = std::move(rx);
  if (r.settle) {
    OrderedJson st = OrderedJson::object();
    st["fixpoint"] = r.settle->fixpoint;
    st["rounds"] = r.settle->rounds;
    st["moved_per_round"] = r.settle->moved_per_round;
    Rational total = 0;
    for (const SettleStone& s : r.settle->stones) total += s.drop;
    put_exact(st, "total_drop", total);
    st["contact_count"] = r.settle->contacts.size();
    doc["settle"] = std::move(st);
  } else {
    doc["settle"] = nullptr;
  }
  doc["certify3d"] = certify3d_summary_json(r.certify);
  doc["time_limit_hit"] = r.time_limit_hit;
  doc["verdict"] = r.time_limit_hit || !r.relaxation.fixpoint || (r.settle && !r.settle->fixpoint) ? "undecided"
                   : r.placed_count() == r.stones.size()                                                ? "all_placed"
                                                                                                        : "some_unplaced";
  return doc;
}

}  // namespace packoracle
