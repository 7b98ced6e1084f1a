// Certify3dReport -> `--format text` summary (issue #9). Doubles are display only.
#include <sstream>

#include "packoracle/certify3d_json.hpp"

namespace packoracle {

std::string to_text(const Certify3dReport& r) {
  std::ostringstream os;
  os << "verdict: " << (r.feasible ? "feasible" : "infeasible") << "\n";
  for (std::size_t i = 0; i < r.stones.size(); ++i) {
    const StoneResult& s = r.stones[i];
    os << "stone " << s.id << ": " << (s.mesh_valid ? "valid" : "INVALID") << (s.rigid ? "" : " NOT_RIGID")
       << " volume=" << to_string(s.volume) << " (" << to_double(s.volume) << ") " << (s.inside ? "inside" : "OUTSIDE");
    if (s.mesh_valid) {
      os << " drop=" << (s.drop_distance ? to_string(*s.drop_distance) : std::string("inf")) << " ("
         << to_string(s.drop_event);
      if (s.drop_against) os << " " << r.stones[*s.drop_against].id;
      else if (s.drop_against_container) os << " container";
      os << ")";
    }
    os << "\n";
  }
  for (const PairResult& p : r.pairs) {
    os << "pair " << r.stones[p.a].id << " " << r.stones[p.b].id << ": " << to_string(p.relation);
    if (p.relation == PairRelation::overlap) {
      os << " volume=" << to_string(p.intersection_volume) << " (" << to_double(p.intersection_volume) << ") witness=("
         << to_string(p.witness->x) << ", " << to_string(p.witness->y) << ", " << to_string(p.witness->z) << ")";
    }
    os << "\n";
  }
  const Metrics& m = r.metrics;
  auto q = [](const std::optional<Rational>& x) {
    return x ? to_string(*x) + " (" + std::to_string(to_double(*x)) + ")" : std::string("n/a");
  };
  os << "used_height: " << to_string(m.used_height) << " (" << to_double(m.used_height) << ")\n";
  os << "rho_honest: " << q(m.rho_honest) << "\nrho_container: " << q(m.rho_container) << "\nrho_bbox: " << q(m.rho_bbox) << "\n";
  return os.str();
}

}  // namespace packoracle
