// StabilityReport -> JSON (issue #10; docs/stability.md §stability output).
#include "packoracle/stability_json.hpp"

#include <cmath>

namespace packoracle {

namespace {

OrderedJson p3(const Point3& p) { return OrderedJson::array({to_json(p.x), to_json(p.y), to_json(p.z)}); }
OrderedJson p3d(const Point3& p) { return OrderedJson::array({to_double(p.x), to_double(p.y), to_double(p.z)}); }
OrderedJson rat(const Rational& x) { return to_json(x); }
OrderedJson vec(const std::vector<Rational>& v) {
  OrderedJson a = OrderedJson::array();
  for (const Rational& x : v) a.push_back(to_json(x));
  return a;
}

OrderedJson lp_json(const PyramidLp& lp) {
  OrderedJson o = OrderedJson::object();
  o["solved"] = lp.solved;
  o["feasible"] = lp.solved ? OrderedJson(lp.feasible) : OrderedJson(nullptr);
  o["verified"] = lp.verified;
  o["slack_optimum"] = rat(lp.objective);
  return o;
}

// Per-stone verdict (docs/stability.md §per-stone): forces on this stone, or its (v, ω) Farkas vector.
OrderedJson stone_verdict_json(const StoneVerdict& v) {
  OrderedJson o = OrderedJson::object();
  o["verdict"] = to_string(v.verdict);
  if (!v.reason.empty()) o["reason"] = v.reason;
  if (v.from_pile) {
    o["certificate"] = "pile_forces";
    return o;
  }
  o["unknowns"] = v.columns;
  if (v.verdict == StabilityVerdict::admissible) {
    o["certificate"] = "local_forces";
    OrderedJson fs = OrderedJson::array();
    for (const LocalForce& f : v.forces) {
      OrderedJson e = OrderedJson::object();
      e["contact"] = f.contact;
      e["point"] = f.point;
      e["force"] = p3(f.force);
      fs.push_back(std::move(e));
    }
    o["forces"] = std::move(fs);
  } else if (v.verdict == StabilityVerdict::not_admissible) {
    o["certificate"] = "local_farkas";
    o["farkas"] = vec(v.farkas);
  }
  return o;
}

}  // namespace

OrderedJson to_json(const StabilityReport& r, const Scene& scene, const StabilityOptions& opt) {
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = to_string(r.verdict);
  if (!r.reason.empty()) doc["reason"] = r.reason;
  doc["friction"] = rat(opt.friction);
  doc["density"] = rat(opt.density);
  doc["facets"] = opt.facets;
  std::vector<const StoneVerdict*> verdict_of(r.stones.size(), nullptr);
  for (std::size_t k = 0; k < r.free_stones.size() && k < r.stone_verdicts.size(); ++k) verdict_of[r.free_stones[k]] = &r.stone_verdicts[k];
  OrderedJson stones = OrderedJson::array();
  for (std::size_t i = 0; i < r.stones.size(); ++i) {
    const StoneBalance& s = r.stones[i];
    OrderedJson o = OrderedJson::object();
    o["id"] = s.id;
    o["fixed"] = s.fixed;
    o["mass"] = rat(s.mass);
    o["mass_double"] = to_double(s.mass);
    o["center_of_mass"] = p3(s.com);
    o["center_of_mass_double"] = p3d(s.com);
    if (!s.fixed) {
      OrderedJson g = OrderedJson::object();
      g["support_points"] = s.support_points;
      g["com_over_support"] = s.com_over_support;
      g["support_hull"] = to_json(s.support_hull);
      if (s.witness_edge) g["witness_edge"] = OrderedJson::array({to_json(s.witness_edge->first), to_json(s.witness_edge->second)});
      o["com_gate"] = std::move(g);
    }
    if (verdict_of[i]) o["equilibrium"] = stone_verdict_json(*verdict_of[i]);
    stones.push_back(std::move(o));
  }
  doc["stones"] = std::move(stones);
  OrderedJson cs = contacts_json(r.contacts, scene);
  if (!r.forces.empty())
    for (std::size_t c = 0; c < cs.size(); ++c) {
      OrderedJson f = OrderedJson::array();
      for (const Point3& p : r.forces[c]) f.push_back(p3(p));
      cs[c]["forces"] = std::move(f);
    }
  doc["contacts"] = std::move(cs);
  OrderedJson cert = OrderedJson::object();
  cert["equations"] = r.rows;
  cert["unknowns"] = r.columns;
  OrderedJson fs = OrderedJson::array();
  for (std::size_t i : r.free_stones) fs.push_back(scene.stones[i].id);
  cert["row_stones"] = std::move(fs);
  cert["inscribed"] = lp_json(r.inscribed);
  cert["circumscribed"] = lp_json(r.circumscribed);
  if (r.verdict == StabilityVerdict::not_admissible) {
    cert["farkas"] = vec(r.circumscribed.farkas);
    OrderedJson ms = OrderedJson::array();
    for (std::size_t i : r.farkas_stones) ms.push_back(scene.stones[i].id);
    cert["farkas_stones"] = std::move(ms);
  }
  OrderedJson br = OrderedJson::object();
  br["mu_in_squared"] = rat(r.mu_in_sq);
  br["mu_in_double"] = std::sqrt(to_double(r.mu_in_sq));
  br["mu_out_squared"] = rat(r.mu_out_sq);
  br["mu_out_double"] = std::sqrt(to_double(r.mu_out_sq));
  cert["friction_bracket"] = std::move(br);
  doc["certificate"] = std::move(cert);
  return doc;
}

}  // namespace packoracle
