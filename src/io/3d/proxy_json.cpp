// ProxyReport -> JSON (issue #9; docs/geom3d.md). Formatting only.
#include "packoracle/proxy_json.hpp"

#include "packoracle/error.hpp"

namespace packoracle {

OrderedJson to_json(const ProxyReport& r) {
  OrderedJson o = OrderedJson::object();
  o["mesh_volume"] = to_json(r.mesh_volume);
  o["union_volume"] = to_json(r.union_volume);
  put_exact(o, "missed_volume", r.missed_volume);
  put_exact(o, "false_volume", r.false_volume);
  o["all_convex"] = r.all_convex;
  OrderedJson ps = OrderedJson::array();
  for (const auto& p : r.pieces) {
    OrderedJson e = OrderedJson::object();
    e["volume"] = to_json(p.volume);
    e["hull_volume"] = to_json(p.hull_volume);
    e["convex"] = p.convex;
    e["concavity_volume"] = to_json(p.hull_volume - p.volume);
    ps.push_back(e);
  }
  o["pieces"] = ps;
  return o;
}

OrderedJson proxy_check_document(const ProxyReport& r, const std::string& file,
                                 const std::vector<std::string>& piece_files, NumberModel numbers) {
  if (piece_files.size() != r.pieces.size())
    throw Error(ErrorCode::internal, "proxy_check_document: one file name per piece is needed");
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = to_string(r.verdict);
  doc["file"] = file;
  doc["numbers"] = to_string(numbers);
  OrderedJson body = to_json(r);
  for (std::size_t i = 0; i < piece_files.size(); ++i) body["pieces"][i]["file"] = piece_files[i];
  for (auto it = body.begin(); it != body.end(); ++it) doc[it.key()] = it.value();
  return doc;
}

}  // namespace packoracle
