// Instance reader of `packoracle nest` (issue #8; docs/nest.md §6): the formats certify reads, as
// instances. jagua-rs/sparrow and packoracle documents go through certify's own readers
// (layout_formats.cpp) with an empty solution; the Frahan fixtures' instance part is read here.
// Number model: exact text under the chosen NumberModel (read_number).
#include <map>

#include "packoracle/error.hpp"
#include "packoracle/nest_json.hpp"

namespace packoracle::nest {

namespace {

using certify::InputFormat;
using certify::Layout;

std::string id_text(const Json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  throw Error(ErrorCode::wrong_type, where + " must be a string or an integer");
}

// Frahan schema (frahan2d/README.md): {sheet:{outer,holes}, parts:[{id,outer,holes,quantity}],
// rotations_deg, spacing, ...}; other keys are descriptive.
Instance read_frahan_instance(const Json& d, const std::string& path, NumberModel m) {
  Instance in;
  in.path = path;
  in.format = InputFormat::frahan;
  Layout& L = in.layout;
  L.format = "frahan";
  L.kind = certify::LayoutKind::sheet;
  L.name = d.contains("name") && d["name"].is_string() ? d["name"].get<std::string>() : path;
  L.instance_path = path;
  certify::Container c;
  c.id = "sheet";
  c.shape = read_shape(require(d, "sheet", "fixture"), m, std::nullopt, "fixture.sheet");
  L.containers.push_back(c);
  std::vector<Rational> rot{Rational(0)};
  if (d.contains("rotations_deg")) {
    const Json& r = d["rotations_deg"];
    if (!r.is_array()) throw Error(ErrorCode::wrong_type, "fixture.rotations_deg must be an array");
    rot.clear();
    for (size_t k = 0; k < r.size(); ++k) rot.push_back(certify::reduce_degrees(read_number(r[k], m, "fixture.rotations_deg")));
    if (rot.empty()) rot.push_back(0);
  }
  if (d.contains("spacing")) in.spacing = read_number(d["spacing"], m, "fixture.spacing");
  const Json& parts = require(d, "parts", "fixture");
  if (!parts.is_array()) throw Error(ErrorCode::wrong_type, "fixture.parts must be an array");
  std::map<std::string, bool> seen;
  for (size_t k = 0; k < parts.size(); ++k) {
    const Json& p = parts[k];
    const std::string where = "fixture.parts[" + std::to_string(k) + "]";
    certify::ItemType t;
    t.id = p.contains("id") ? id_text(p["id"], where + ".id") : std::to_string(k);
    if (seen[t.id]) t.id += "#" + std::to_string(k);  // ids must be unique in the layout document
    seen[t.id] = true;
    Json shape = Json::object();
    shape["outer"] = require(p, "outer", where);
    if (p.contains("holes")) shape["holes"] = p["holes"];
    t.shape = read_shape(shape, m, static_cast<long>(k), where);
    t.demand = p.contains("quantity") ? p["quantity"].get<long>() : 1;
    if (t.demand < 0) throw Error(ErrorCode::invalid_argument, where + ".quantity must be >= 0", static_cast<long>(k));
    t.orientations = rot;
    L.items.push_back(std::move(t));
  }
  return in;
}

}  // namespace

Instance read_instance(const std::string& path, InputFormat format, NumberModel m) {
  Json d = read_json_file(path);
  if (!d.is_object()) throw Error(ErrorCode::wrong_type, path + ": an instance must be a JSON object");
  InputFormat f = format;
  if (f == InputFormat::automatic) {
    if (d.contains("packoracle_layout")) f = InputFormat::packoracle;
    else if (d.contains("parts") && d.contains("sheet")) f = InputFormat::frahan;
    else if (d.contains("items") || d.contains("instance")) f = InputFormat::jagua;
    else throw Error(ErrorCode::invalid_argument, path + ": cannot detect the instance format (jagua-rs items, Frahan parts, packoracle_layout); use --input-format");
  }
  try {
    if (f == InputFormat::frahan) return read_frahan_instance(d, path, m);
    certify::ReadRequest rq;
    rq.layout_path = path;
    rq.numbers = m;
    rq.format = f;
    if (f == InputFormat::packoracle) {
      if (!d.contains("placements")) d["placements"] = Json::array();
    } else if (f == InputFormat::jagua && d.contains("items") && !d.contains("solution") && !d.contains("layout") && !d.contains("layouts")) {
      // a bare instance: read as an ExtSPOutput / BPP document with an empty solution
      Json sol = Json::object();
      if (d.contains("strip_height")) {
        sol["strip_width"] = 1;
        sol["layout"] = Json{{"container_id", 0}, {"placed_items", Json::array()}};
      } else if (d.contains("bins") && d["bins"].is_array()) {
        Json lays = Json::array();
        for (const Json& b : d["bins"]) lays.push_back(Json{{"container_id", require(b, "id", "instance.bins[]")}, {"placed_items", Json::array()}});
        sol["layouts"] = std::move(lays);
      }
      d["solution"] = std::move(sol);
    }
    std::vector<Layout> ls = certify::read_layouts(d, rq);
    Instance in;
    in.path = path;
    in.format = f;
    in.layout = std::move(ls.at(0));
    in.layout.placements.clear();
    in.layout.claims.clear();
    if (in.layout.instance_path.empty()) in.layout.instance_path = path;
    return in;
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::wrong_type, path + ": " + e.what());
  }
}

}  // namespace packoracle::nest
