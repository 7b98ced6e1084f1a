// JSON of Point3 / Box3 and the `--format text` form of the 3D documents (issue #9).
#include "packoracle/mesh_json.hpp"

namespace packoracle {

OrderedJson to_json(const Point3& p) { return OrderedJson::array({to_json(p.x), to_json(p.y), to_json(p.z)}); }

OrderedJson to_json(const Box3& b) {
  OrderedJson o = OrderedJson::object();
  o["min"] = to_json(b.min);
  o["max"] = to_json(b.max);
  return o;
}

OrderedJson to_json_double(const Point3& p) { return OrderedJson::array({to_double(p.x), to_double(p.y), to_double(p.z)}); }

std::string key_value_text(const OrderedJson& doc) {
  std::string out;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    out += it.key() + ": ";
    out += it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
    out += "\n";
  }
  return out;
}

}  // namespace packoracle
