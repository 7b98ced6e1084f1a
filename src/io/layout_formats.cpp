// Layout readers for `certify` (issue #3; docs/certify2d.md §1). Every number goes through
// read_number (exact text) and the requested number model. jagua-rs/sparrow schema: ESICUP
// README §4 (ExtSPInstance / ExtSPSolution / ExtBPSolution); Frahan schema: frahan2d/README.md.
#include "packoracle/layout_formats.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"
#include "src/io/sparrow_reader.hpp"

namespace packoracle::certify {

namespace fs = std::filesystem;

namespace {

// θ mod 360 in [0, 360)
Rational mod360(const Rational& deg) { return floor_mod(deg, 360); }

std::string number_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  throw Error(ErrorCode::wrong_type, "expected a number");
}

long read_long(const Json& v, const std::string& where) {
  if (!v.is_number_integer()) throw Error(ErrorCode::wrong_type, where + " must be an integer");
  return v.get<long>();
}

std::string id_text(const Json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  throw Error(ErrorCode::wrong_type, where + " must be a string or an integer");
}

// read_ring / read_point without building a location string per number (issue #12 goal B: those
// were three allocations per vertex). On any error the ring is read again by read_ring /
// read_point with the locations, which throw the same typed error.
const std::string kNoWhere;
Ring read_ring_quiet(const Json& v, NumberModel m, const std::string& where) {
  if (!v.is_array()) return read_ring(v, m, where);
  limits::check_input_size(limits::InputCount::shape_vertices, v.size(), where);
  Ring r;
  r.reserve(v.size());
  try {
    for (const Json& p : v) {
      if (!p.is_array() || p.size() != 2) return read_ring(v, m, where);
      r.push_back({read_number(p[0], m, kNoWhere), read_number(p[1], m, kNoWhere)});
    }
  } catch (const Error&) {
    return read_ring(v, m, where);
  }
  return r;
}
Point2 read_point_quiet(const Json& v, NumberModel m, const std::string& where) {
  if (!v.is_array() || v.size() != 2) return read_point(v, m, where);
  try {
    return {read_number(v[0], m, kNoWhere), read_number(v[1], m, kNoWhere)};
  } catch (const Error&) {
    return read_point(v, m, where);
  }
}

bool is_axis_rectangle(const Polygon& p) {
  if (!p.holes.empty() || p.outer.size() != 4) return false;
  const Box2 b = bounding_box(p);
  for (const Point2& v : p.outer)
    if ((v.x != b.min.x && v.x != b.max.x) || (v.y != b.min.y && v.y != b.max.y)) return false;
  return true;
}

}  // namespace

// shared with the direct sparrow reader (src/io/sparrow_reader.hpp)
namespace detail {
Container rectangle_container(const Rational& w, const Rational& h, const std::string& id) {
  if (w <= 0 || h <= 0) throw Error(ErrorCode::invalid_argument, "strip width and height must be > 0");
  Container c;
  c.id = id;
  c.shape = make_polygon({{Rational(0), Rational(0)}, {w, Rational(0)}, {w, h}, {Rational(0), h}}, {});
  c.is_rectangle = true;
  return c;
}

}  // namespace detail

namespace {
using detail::rectangle_container;

// jagua-rs shape: {"type": simple_polygon|polygon|rectangle|multi_polygon, "data": ...}
Polygon read_jagua_shape(const Json& s, NumberModel m, std::optional<long> item, const std::string& where) {
  if (!s.is_object()) throw Error(ErrorCode::wrong_type, where + " must be an object", item);
  const std::string type = require(s, "type", where).get<std::string>();
  const Json& d = require(s, "data", where);
  try {
    if (type == "simple_polygon") return make_polygon(read_ring_quiet(d, m, where + ".data"), {}, item);
    if (type == "polygon") {
      Ring outer = read_ring_quiet(require(d, "outer", where + ".data"), m, where + ".data.outer");
      std::vector<Ring> holes;
      if (d.contains("inner"))
        for (size_t h = 0; h < d["inner"].size(); ++h)
          holes.push_back(read_ring_quiet(d["inner"][h], m, where + ".data.inner[" + std::to_string(h) + "]"));
      limits::check_input_size(limits::InputCount::shape_vertices, limits::shape_vertex_count(outer, holes), where);
      return make_polygon(std::move(outer), std::move(holes), item);
    }
    if (type == "rectangle") {
      const Rational x0 = read_number(require(d, "x_min", where), m, where + ".x_min");
      const Rational y0 = read_number(require(d, "y_min", where), m, where + ".y_min");
      const Rational w = read_number(require(d, "width", where), m, where + ".width");
      const Rational h = read_number(require(d, "height", where), m, where + ".height");
      return make_polygon({{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}, {}, item);
    }
  } catch (const Error& e) {
    if (item && !e.item()) throw e.with_item(*item);
    throw;
  }
  throw Error(ErrorCode::invalid_argument, where + ": shape type '" + type + "' is not supported (jagua-rs rejects multi_polygon too)", item);
}

void read_jagua_items(const Json& inst, NumberModel m, Layout& L) {
  const Json& items = require(inst, "items", "instance");
  if (!items.is_array()) throw Error(ErrorCode::wrong_type, "instance.items must be an array");
  L.items.resize(items.size());
  std::vector<bool> seen(items.size(), false);
  for (size_t k = 0; k < items.size(); ++k) {
    const Json& it = items[k];
    const std::string where = "instance.items[" + std::to_string(k) + "]";
    const long id = read_long(require(it, "id", where), where + ".id");
    if (id < 0 || id >= static_cast<long>(items.size()) || seen[id])
      throw Error(ErrorCode::invalid_argument, where + ": item ids must be 0..n-1 without repeats", static_cast<long>(k));
    seen[id] = true;
    ItemType& t = L.items[id];
    t.id = std::to_string(id);
    t.demand = read_long(require(it, "demand", where), where + ".demand");
    if (t.demand < 0) throw Error(ErrorCode::invalid_argument, where + ".demand must be >= 0", id);
    t.shape = read_jagua_shape(require(it, "shape", where), m, id, where + ".shape");
    if (it.contains("allowed_orientations") && !it["allowed_orientations"].is_null()) {
      std::vector<Rational> o;
      const Json& a = it["allowed_orientations"];
      if (!a.is_array()) throw Error(ErrorCode::wrong_type, where + ".allowed_orientations must be an array", id);
      for (size_t q = 0; q < a.size(); ++q) o.push_back(mod360(read_number(a[q], m, where + ".allowed_orientations")));
      if (o.empty()) o.push_back(0);  // [] = no rotation (ESICUP README §4.1)
      t.orientations = std::move(o);
    }  // missing = continuous rotation
    if (it.contains("min_quality") && !it["min_quality"].is_null())
      t.min_quality = read_long(it["min_quality"], where + ".min_quality");
  }
}

void read_jagua_placements(const Json& placed, NumberModel m, size_t container, Layout& L, const std::string& where) {
  if (!placed.is_array()) throw Error(ErrorCode::wrong_type, where + " must be an array");
  L.placements.reserve(L.placements.size() + placed.size());
  for (size_t k = 0; k < placed.size(); ++k) {
    const Json& p = placed[k];
    const std::string w = where + "[" + std::to_string(k) + "]";
    Placement pl;
    const long id = read_long(require(p, "item_id", w), w + ".item_id");
    if (id < 0 || id >= static_cast<long>(L.items.size()))
      throw Error(ErrorCode::invalid_argument, w + ": item_id " + std::to_string(id) + " is not in the instance",
                  static_cast<long>(L.placements.size()));
    pl.item = static_cast<size_t>(id);
    const Json& tr = require(p, "transformation", w);
    pl.rotation_deg = read_number(require(tr, "rotation", w + ".transformation"), m, w + ".transformation.rotation");
    pl.translation = read_point_quiet(require(tr, "translation", w + ".transformation"), m, w + ".transformation.translation");
    pl.container = container;
    L.placements.push_back(std::move(pl));
  }
}

}  // namespace

namespace detail {
std::string resolve_instance(const std::string& solution_path, const std::string& rel) {
  fs::path r(rel);
  if (r.is_absolute()) return rel;
  fs::path dir = solution_path == "-" ? fs::current_path() : fs::absolute(fs::path(solution_path)).parent_path();
  // the "instance" key is relative to the data folder (e.g. esicup/): walk up from the solution
  for (fs::path d = dir;; d = d.parent_path()) {
    std::error_code ec;
    if (fs::exists(d / r, ec)) return (d / r).lexically_normal().string();
    if (d == d.parent_path()) break;
  }
  throw Error(ErrorCode::io_error, "instance '" + rel + "' named by " + solution_path +
                                       " not found in any parent folder (pass --instance)");
}

std::string stem_of(const std::string& path) {
  std::string s = fs::path(path).filename().string();
  for (const char* suf : {".solution.json", ".json"}) {
    const std::string f(suf);
    if (s.size() > f.size() && s.compare(s.size() - f.size(), f.size(), f) == 0) return s.substr(0, s.size() - f.size());
  }
  return s;
}

}  // namespace detail

namespace {
using detail::resolve_instance;
using detail::stem_of;

Layout read_jagua(const Json& sol_doc, const ReadRequest& rq) {
  const NumberModel m = rq.numbers;
  Layout L;
  L.name = stem_of(rq.layout_path);
  // ExtSPOutput: instance keys flattened at the top + "solution"
  const bool combined = sol_doc.contains("items") && sol_doc.contains("solution");
  Json inst_doc;
  const Json* inst = nullptr;
  const Json* sol = &sol_doc;
  if (combined && !rq.instance_path) {
    inst = &sol_doc;
    sol = &sol_doc["solution"];
    L.instance_path = rq.layout_path;
  } else {
    std::string ipath;
    if (rq.instance_path) ipath = *rq.instance_path;
    else if (sol_doc.contains("instance") && sol_doc["instance"].is_string())
      ipath = resolve_instance(rq.layout_path, sol_doc["instance"].get<std::string>());
    else
      throw Error(ErrorCode::missing_key, rq.layout_path + ": jagua-rs solution without an \"instance\" key: pass --instance");
    inst_doc = read_json_file(ipath);
    inst = &inst_doc;
    if (combined) sol = &sol_doc["solution"];
    L.instance_path = ipath;
  }
  read_jagua_items(*inst, m, L);
  auto add_claim = [&](const Json& obj, const char* key, const std::string& source) {
    if (obj.is_object() && obj.contains(key) && (obj[key].is_string() || obj[key].is_number()))
      L.claims.push_back({key, number_text(obj[key]), source});
  };
  if (inst->contains("strip_height")) {
    L.format = "jagua-spp";
    L.kind = LayoutKind::strip;
    L.strip_height = read_number((*inst)["strip_height"], m, "instance.strip_height");
    L.strip_width = read_number(require(*sol, "strip_width", "solution"), m, "solution.strip_width");
    L.containers.push_back(rectangle_container(*L.strip_width, *L.strip_height, "strip"));
    const Json& lay = require(*sol, "layout", "solution");
    read_jagua_placements(require(lay, "placed_items", "solution.layout"), m, 0, L, "solution.layout.placed_items");
    if (sol->contains("density")) add_claim(*sol, "density", "solution.density");
    else add_claim(lay, "density", "solution.layout.density");
  } else if (inst->contains("bins")) {
    L.format = "jagua-bpp";
    L.kind = LayoutKind::bins;
    std::map<long, Container> bins;
    const Json& bs = (*inst)["bins"];
    for (size_t b = 0; b < bs.size(); ++b) {
      const std::string where = "instance.bins[" + std::to_string(b) + "]";
      const long id = read_long(require(bs[b], "id", where), where + ".id");
      Container c;
      c.id = std::to_string(id);
      c.shape = read_jagua_shape(require(bs[b], "shape", where), m, std::nullopt, where + ".shape");
      c.stock = bs[b].contains("stock") ? read_long(bs[b]["stock"], where + ".stock") : -1;
      if (bs[b].contains("zones"))
        for (size_t z = 0; z < bs[b]["zones"].size(); ++z) {
          const Json& zj = bs[b]["zones"][z];
          const std::string zw = where + ".zones[" + std::to_string(z) + "]";
          c.zones.push_back({read_long(require(zj, "quality", zw), zw + ".quality"),
                             read_jagua_shape(require(zj, "shape", zw), m, std::nullopt, zw + ".shape")});
        }
      c.is_rectangle = is_axis_rectangle(c.shape);
      bins[id] = std::move(c);
    }
    const Json& lays = require(*sol, "layouts", "solution");
    for (size_t k = 0; k < lays.size(); ++k) {
      const std::string where = "solution.layouts[" + std::to_string(k) + "]";
      const long cid = read_long(require(lays[k], "container_id", where), where + ".container_id");
      if (!bins.count(cid)) throw Error(ErrorCode::invalid_argument, where + ": unknown bin id " + std::to_string(cid));
      L.containers.push_back(bins[cid]);
      read_jagua_placements(require(lays[k], "placed_items", where), m, k, L, where + ".placed_items");
    }
    add_claim(*sol, "density", "solution.density");
  } else {
    throw Error(ErrorCode::invalid_argument, "jagua-rs instance has neither strip_height (SPP) nor bins (BPP)");
  }
  return L;
}

Layout read_own(const Json& d, const ReadRequest& rq) {
  const NumberModel m = rq.numbers;
  check_keys(d, {"packoracle_layout", "name", "sheet", "strip", "zones", "items", "placements", "claims", "notes"}, "layout");
  Layout L;
  L.format = "packoracle";
  L.name = d.contains("name") ? d["name"].get<std::string>() : stem_of(rq.layout_path);
  if (d.contains("strip") == d.contains("sheet"))
    throw Error(ErrorCode::invalid_argument, "layout: give exactly one of \"sheet\" and \"strip\"");
  if (d.contains("strip")) {
    const Json& s = d["strip"];
    check_keys(s, {"width", "height"}, "layout.strip");
    L.kind = LayoutKind::strip;
    L.strip_width = read_number(require(s, "width", "layout.strip"), m, "layout.strip.width");
    L.strip_height = read_number(require(s, "height", "layout.strip"), m, "layout.strip.height");
    L.containers.push_back(rectangle_container(*L.strip_width, *L.strip_height, "strip"));
  } else {
    L.kind = LayoutKind::sheet;
    Container c;
    c.id = "sheet";
    c.shape = read_shape(d["sheet"], m, std::nullopt, "layout.sheet");
    c.is_rectangle = is_axis_rectangle(c.shape);
    if (d.contains("zones"))
      for (size_t z = 0; z < d["zones"].size(); ++z) {
        const Json& zj = d["zones"][z];
        const std::string zw = "layout.zones[" + std::to_string(z) + "]";
        check_keys(zj, {"quality", "shape"}, zw);
        c.zones.push_back({read_long(require(zj, "quality", zw), zw + ".quality"), read_shape(require(zj, "shape", zw), m, std::nullopt, zw + ".shape")});
      }
    L.containers.push_back(std::move(c));
  }
  std::map<std::string, size_t> by_id;
  const Json& items = require(d, "items", "layout");
  for (size_t k = 0; k < items.size(); ++k) {
    const Json& it = items[k];
    const std::string where = "layout.items[" + std::to_string(k) + "]";
    check_keys(it, {"id", "shape", "demand", "orientations", "min_quality"}, where);
    ItemType t;
    t.id = id_text(require(it, "id", where), where + ".id");
    if (by_id.count(t.id)) throw Error(ErrorCode::invalid_argument, where + ": duplicate item id '" + t.id + "'", static_cast<long>(k));
    t.shape = read_shape(require(it, "shape", where), m, static_cast<long>(k), where + ".shape");
    t.demand = it.contains("demand") ? read_long(it["demand"], where + ".demand") : 1;
    if (it.contains("orientations")) {
      const Json& o = it["orientations"];
      if (o.is_string() && o.get<std::string>() == "any") {
      } else if (o.is_array()) {
        std::vector<Rational> v;
        for (size_t q = 0; q < o.size(); ++q) v.push_back(mod360(read_number(o[q], m, where + ".orientations")));
        if (v.empty()) v.push_back(0);
        t.orientations = std::move(v);
      } else {
        throw Error(ErrorCode::wrong_type, where + ".orientations must be an array of degrees or \"any\"", static_cast<long>(k));
      }
    } else {
      t.orientations = std::vector<Rational>{Rational(0)};  // default: no rotation
    }
    if (it.contains("min_quality")) t.min_quality = read_long(it["min_quality"], where + ".min_quality");
    by_id[t.id] = L.items.size();
    L.items.push_back(std::move(t));
  }
  const Json& pls = require(d, "placements", "layout");
  for (size_t k = 0; k < pls.size(); ++k) {
    const Json& p = pls[k];
    const std::string where = "layout.placements[" + std::to_string(k) + "]";
    check_keys(p, {"item", "rotation", "translation"}, where);
    const std::string id = id_text(require(p, "item", where), where + ".item");
    if (!by_id.count(id)) throw Error(ErrorCode::invalid_argument, where + ": unknown item '" + id + "'", static_cast<long>(k));
    Placement pl;
    pl.item = by_id[id];
    if (p.contains("rotation")) pl.rotation_deg = read_number(p["rotation"], m, where + ".rotation");
    if (p.contains("translation")) pl.translation = read_point(p["translation"], m, where + ".translation");
    L.placements.push_back(std::move(pl));
  }
  if (d.contains("claims")) {
    const Json& c = d["claims"];
    if (!c.is_object()) throw Error(ErrorCode::wrong_type, "layout.claims must be an object");
    for (auto it = c.begin(); it != c.end(); ++it) L.claims.push_back({it.key(), number_text(it.value()), "layout.claims"});
  }
  return L;
}

std::vector<Layout> read_frahan(const Json& d, const ReadRequest& rq) {
  const NumberModel m = rq.numbers;
  Container sheet;
  sheet.id = "sheet";
  sheet.shape = read_shape(require(d, "sheet", "fixture"), m, std::nullopt, "fixture.sheet");
  sheet.is_rectangle = is_axis_rectangle(sheet.shape);
  long total = 0;
  for (const Json& p : require(d, "parts", "fixture")) total += p.contains("quantity") ? read_long(p["quantity"], "quantity") : 1;
  const Json& cl = require(d, "claimed_layouts", "fixture");
  if (!cl.is_object()) throw Error(ErrorCode::wrong_type, "claimed_layouts must be an object");
  std::vector<Layout> out;
  for (auto it = cl.begin(); it != cl.end(); ++it) {
    if (rq.layout_name && it.key() != *rq.layout_name) continue;
    Layout L;
    L.format = "frahan";
    L.kind = LayoutKind::sheet;
    L.name = it.key();
    L.instance_path = rq.layout_path;
    L.containers.push_back(sheet);
    L.demand_rule = DemandRule::at_most;
    L.max_total_items = total;
    const Json& polys = require(it.value(), "placed_polygons", "claimed_layouts." + it.key());
    for (size_t k = 0; k < polys.size(); ++k) {
      Placement pl;
      pl.placed = make_polygon(read_ring(polys[k], m, "placed_polygons[" + std::to_string(k) + "]"), {}, static_cast<long>(k));
      L.placements.push_back(std::move(pl));
    }
    // claims: claimed[source][layout name][metric] and claimed[source]["<layout name> <metric>"]
    if (d.contains("claimed") && d["claimed"].is_object())
      for (auto s = d["claimed"].begin(); s != d["claimed"].end(); ++s) {
        if (!s.value().is_object()) continue;
        for (auto k = s.value().begin(); k != s.value().end(); ++k) {
          if (k.key() == L.name && k.value().is_object()) {
            for (auto f = k.value().begin(); f != k.value().end(); ++f)
              if (f.value().is_string() || f.value().is_number()) L.claims.push_back({f.key(), number_text(f.value()), s.key()});
          } else if (k.key().rfind(L.name + " ", 0) == 0 && (k.value().is_string() || k.value().is_number())) {
            L.claims.push_back({k.key().substr(L.name.size() + 1), number_text(k.value()), s.key()});
          }
        }
      }
    out.push_back(std::move(L));
  }
  if (rq.layout_name && out.empty()) throw Error(ErrorCode::invalid_argument, "no claimed layout named '" + *rq.layout_name + "'");
  return out;
}

}  // namespace

InputFormat parse_input_format(const std::string& name) {
  if (name == "auto") return InputFormat::automatic;
  if (name == "packoracle") return InputFormat::packoracle;
  if (name == "jagua") return InputFormat::jagua;
  if (name == "frahan") return InputFormat::frahan;
  throw Error(ErrorCode::invalid_argument, "unknown input format '" + name + "' (auto, packoracle, jagua, frahan)");
}

InputFormat detect_format(const Json& d) {
  if (!d.is_object()) throw Error(ErrorCode::wrong_type, "layout document must be a JSON object");
  if (d.contains("packoracle_layout")) return InputFormat::packoracle;
  if (d.contains("claimed_layouts")) return InputFormat::frahan;
  if (d.contains("layout") || d.contains("layouts") || d.contains("solution")) return InputFormat::jagua;
  throw Error(ErrorCode::invalid_argument,
              "cannot detect the layout format (expected \"packoracle_layout\", jagua-rs \"layout\"/\"layouts\"/\"solution\", "
              "or Frahan \"claimed_layouts\"); use --input-format");
}

// Input size limit (issue #13): item types and placements per layout.
void check_layout_size(const Layout& L, const std::string& where) {
  limits::check_input_size(limits::InputCount::layout_items, L.items.size(), where + ": item types");
  limits::check_input_size(limits::InputCount::layout_items, L.placements.size(), where + ": placements");
}

// The direct reader first (issue #12 goal B); the DOM reader for every other document and every error.
std::vector<Layout> read_layouts(const ReadRequest& rq) {
  const std::string text = read_text_file(rq.layout_path);
  if (std::optional<Layout> L = detail::read_sparrow_direct(rq, text)) {
    std::vector<Layout> out;
    out.push_back(std::move(*L));
    return out;
  }
  return read_layouts(parse_json_exact(text, rq.layout_path), rq);
}

std::vector<Layout> read_layouts(const Json& d, const ReadRequest& rq) {
  const InputFormat f = rq.format == InputFormat::automatic ? detect_format(d) : rq.format;
  if (rq.layout_name && f != InputFormat::frahan) throw Error(ErrorCode::invalid_argument, "--layout applies to Frahan fixtures only");
  try {
    std::vector<Layout> out;
    switch (f) {
      case InputFormat::packoracle: out.push_back(read_own(d, rq)); break;  // moved (a braced list copies)
      case InputFormat::jagua: out.push_back(read_jagua(d, rq)); break;
      case InputFormat::frahan: out = read_frahan(d, rq); break;
      default: throw Error(ErrorCode::internal, "unreachable format");
    }
    for (const Layout& L : out) check_layout_size(L, rq.layout_path);
    return out;
  } catch (const nlohmann::json::exception& e) {
    // a value of the wrong JSON type somewhere the schema expects another: invalid input, not a crash
    throw Error(ErrorCode::wrong_type, rq.layout_path + ": " + e.what());
  }
  throw Error(ErrorCode::internal, "unreachable format");
}

}  // namespace packoracle::certify
