// Writers of `packoracle nest` (issue #8; docs/nest.md §6): the result document, packoracle's
// layout document and the jagua-rs/sparrow solution, written from the typed NestResult.
// Number model: exact "p/q" text with a double beside it; the jagua solution uses exact decimal
// literals (or "p/q" strings for rationals without a finite decimal expansion).
#include <filesystem>
#include <map>

#include "packoracle/certify_json.hpp"
#include "packoracle/error.hpp"
#include "packoracle/nest_json.hpp"
#include "packoracle/svg.hpp"

namespace packoracle::nest {

namespace {

OrderedJson exact(const Rational& x) { return packoracle::to_json(x); }
void put(OrderedJson& o, const std::string& key, const Rational& x) {
  o[key] = packoracle::to_json(x);
  o[key + "_double"] = to_double(x);
}

const char* kind_name(certify::LayoutKind k) {
  return k == certify::LayoutKind::strip ? "strip" : k == certify::LayoutKind::bins ? "bins" : "sheet";
}

// An exact decimal literal for x when its denominator is 2^a·5^b, else nullopt.
std::optional<std::string> finite_decimal(const Rational& x) {
  mpz_class den = x.get_den();
  int twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2, ++twos;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5, ++fives;
  if (den != 1) return std::nullopt;
  const int digits = std::max(twos, fives);
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  mpz_class n = x.get_num() * scale / x.get_den();
  const bool neg = n < 0;
  if (neg) n = -n;
  std::string s = n.get_str();
  if (digits > 0) {
    if (static_cast<int>(s.size()) <= digits) s = std::string(digits - s.size() + 1, '0') + s;
    s.insert(s.size() - digits, ".");
  }
  return (neg ? "-" : "") + s;
}

// JSON number placeholders: nlohmann has no raw literals, so numbers are written as marked strings
// and unquoted after dump (the marker cannot occur in any other string of these documents).
const std::string kNum = "\x01num:";
OrderedJson jnum(const Rational& x) {
  if (auto d = finite_decimal(x)) return kNum + *d;
  return packoracle::to_string(x);
}
std::string unmark(std::string text) {
  const std::string quoted = "\"\\u0001num:";
  for (size_t p; (p = text.find(quoted)) != std::string::npos;) {
    const size_t e = text.find('"', p + quoted.size());
    text = text.substr(0, p) + text.substr(p + quoted.size(), e - p - quoted.size()) + text.substr(e + 1);
  }
  return text;
}

OrderedJson options_json(const NestResult& r) {
  OrderedJson o = OrderedJson::object();
  o["rule"] = to_string(r.rule);
  o["spacing"] = exact(r.options.spacing);
  o["margin"] = exact(r.options.margin);
  o["orders"] = r.options.orders;
  o["seed"] = r.options.seed;
  o["time_limit"] = r.options.time_limit;
  o["angle_bits"] = r.options.angle_bits;
  if (r.options.mode == Mode::boundary) {  // only in boundary mode: bottom-left output is unchanged
    o["mode"] = to_string(r.options.mode);
    o["kappa"] = exact(r.options.kappa);
    if (r.options.tolerance) o["tolerance"] = exact(*r.options.tolerance);  // only when given
  }
  return o;
}

OrderedJson order_json(const OrderSummary& s) {
  OrderedJson o = OrderedJson::object();
  o["index"] = s.index;
  o["kind"] = to_string(s.kind);
  o["seed"] = s.seed ? OrderedJson(*s.seed) : OrderedJson(nullptr);
  o["complete"] = s.complete;
  o["placed"] = s.placed;
  put(o, "placed_area", s.placed_area);
  if (s.strip_length) put(o, "strip_length", *s.strip_length);
  o["bins_used"] = s.bins_used;
  return o;
}

}  // namespace

OrderedJson to_json(const NestResult& r, const Instance& inst) {
  const certify::Layout& L = inst.layout;
  OrderedJson n = OrderedJson::object();
  n["instance"] = escape_invalid_utf8(inst.path);
  n["name"] = escape_invalid_utf8(L.name);
  n["kind"] = kind_name(r.kind);
  n["options"] = options_json(r);
  if (inst.spacing) n["instance_spacing"] = exact(*inst.spacing);
  long demanded = 0;
  for (const certify::ItemType& t : L.items) demanded += t.demand;
  n["complete"] = r.complete;
  n["budget_exhausted"] = r.budget_exhausted;
  n["all_placed"] = r.unplaced.empty();
  n["demanded"] = demanded;
  n["placed"] = static_cast<long>(r.placements.size());
  OrderedJson m = OrderedJson::object();
  put(m, "placed_area", r.placed_area);
  put(m, "container_area", r.container_area);
  put(m, "utilization", r.utilization);
  if (r.strip_length) {
    put(m, "strip_length", *r.strip_length);
    put(m, "strip_height", *r.strip_height);
    put(m, "density", *r.density);
  }
  if (r.kind == certify::LayoutKind::bins) m["bins_used"] = static_cast<long>(r.bins.size());
  put(m, "max_angle_error_bound_rad", r.max_angle_error_bound);
  n["metrics"] = std::move(m);
  n["chosen_order"] = order_json(r.orders[r.chosen_order]);
  OrderedJson orders = OrderedJson::array();
  for (const OrderSummary& s : r.orders) orders.push_back(order_json(s));
  n["orders"] = std::move(orders);
  OrderedJson pls = OrderedJson::array();
  for (size_t i = 0; i < r.placements.size(); ++i) {
    const PlacedPart& p = r.placements[i];
    OrderedJson o = OrderedJson::object();
    o["step"] = static_cast<long>(i);
    o["item"] = L.items[p.item].id;
    o["copy"] = p.copy;
    o["rotation"] = exact(p.rotation_deg);
    o["exact_rotation"] = p.exact_angle;
    if (!p.exact_angle) o["cos_sin"] = OrderedJson::array({exact(p.cos_t), exact(p.sin_t)});
    o["translation"] = packoracle::to_json(p.translation);
    if (r.kind == certify::LayoutKind::bins) o["bin"] = static_cast<long>(p.container);
    o["dimension"] = p.dimension;
    if (r.options.mode == Mode::boundary) o["placed_by"] = p.by_boundary ? "boundary" : "bottom-left";
    pls.push_back(std::move(o));
  }
  n["placements"] = std::move(pls);
  OrderedJson un = OrderedJson::array();
  for (const UnplacedPart& u : r.unplaced) {
    OrderedJson o = OrderedJson::object();
    o["item"] = L.items[u.item].id;
    o["copy"] = u.copy;
    o["reason"] = to_string(u.reason);
    un.push_back(std::move(o));
  }
  n["unplaced"] = std::move(un);
  OrderedJson st = OrderedJson::object();
  st["steps"] = r.stats.steps;
  st["rotations_tried"] = r.stats.rotations_tried;
  st["rotations_pruned"] = r.stats.rotations_pruned;
  st["feasible_calls"] = r.stats.feasible_calls;
  st["nfp_computed"] = r.stats.nfp_computed;
  st["nfp_reused"] = r.stats.nfp_reused;
  st["obstacles_skipped"] = r.stats.obstacles_skipped;
  st["undecided_candidates"] = r.stats.undecided_candidates;
  if (r.options.mode == Mode::boundary) {
    st["boundary_candidates"] = r.stats.boundary_candidates;
    st["boundary_placements"] = r.stats.boundary_placements;
    st["boundary_fallbacks"] = r.stats.boundary_fallbacks;
    st["rim_full_skips"] = r.stats.rim_full_skips;
  }
  n["stats"] = std::move(st);
  OrderedJson c = OrderedJson::object();
  c["verdict"] = certify::to_string(r.report.verdict);
  c["report"] = certify::to_json(r.report);
  n["certificate"] = std::move(c);
  OrderedJson doc = OrderedJson::object();
  doc["nest"] = std::move(n);
  return doc;
}

OrderedJson to_layout_document(const NestResult& r, const Instance& inst, size_t bin) {
  const certify::Layout& L = r.layout;
  OrderedJson d = OrderedJson::object();
  d["packoracle_layout"] = 1;
  d["name"] = escape_invalid_utf8(inst.layout.name) + (r.kind == certify::LayoutKind::bins ? " bin " + std::to_string(bin) : "");
  if (r.kind == certify::LayoutKind::strip) {
    OrderedJson s = OrderedJson::object();
    s["width"] = exact(*L.strip_width);
    s["height"] = exact(*L.strip_height);
    d["strip"] = std::move(s);
  } else {
    d["sheet"] = packoracle::to_json(L.containers.at(bin).shape);
  }
  // items: one per type with demand = copies placed (in this bin); a non-quarter placement becomes
  // its own item "<id>@<k>" whose shape is the exactly rotated polygon (rotation 0 in the document)
  OrderedJson items = OrderedJson::array(), pls = OrderedJson::array();
  std::vector<long> count(L.items.size(), 0);
  std::map<std::pair<size_t, std::string>, long> derived;
  std::vector<std::pair<std::string, Polygon>> derived_items;
  std::vector<long> derived_count;
  for (const PlacedPart& p : r.placements) {
    if (p.container != bin) continue;
    OrderedJson o = OrderedJson::object();
    if (p.exact_angle) {
      ++count[p.item];
      o["item"] = L.items[p.item].id;
      o["rotation"] = exact(p.rotation_deg);
    } else {
      const std::string key = packoracle::to_string(p.rotation_deg);
      auto it = derived.find({p.item, key});
      if (it == derived.end()) {
        it = derived.emplace(std::make_pair(p.item, key), static_cast<long>(derived_items.size())).first;
        derived_items.push_back({L.items[p.item].id + "@" + key, rotated(L.items[p.item].shape, p.cos_t, p.sin_t)});
        derived_count.push_back(0);
      }
      ++derived_count[it->second];
      o["item"] = derived_items[it->second].first;
      o["rotation"] = "0";
    }
    o["translation"] = packoracle::to_json(p.translation);
    pls.push_back(std::move(o));
  }
  for (size_t t = 0; t < L.items.size(); ++t) {
    OrderedJson o = OrderedJson::object();
    o["id"] = L.items[t].id;
    o["shape"] = packoracle::to_json(L.items[t].shape);
    o["demand"] = count[t];
    if (L.items[t].orientations) {
      OrderedJson a = OrderedJson::array();
      for (const Rational& x : *L.items[t].orientations) a.push_back(exact(x));
      o["orientations"] = std::move(a);
    } else {
      o["orientations"] = "any";
    }
    items.push_back(std::move(o));
  }
  for (size_t k = 0; k < derived_items.size(); ++k) {
    OrderedJson o = OrderedJson::object();
    o["id"] = derived_items[k].first;
    o["shape"] = packoracle::to_json(derived_items[k].second);
    o["demand"] = derived_count[k];
    o["orientations"] = OrderedJson::array({"0"});
    items.push_back(std::move(o));
  }
  d["items"] = std::move(items);
  d["placements"] = std::move(pls);
  return d;
}

std::string to_jagua_solution(const NestResult& r, const Instance& inst) {
  if (inst.format != certify::InputFormat::jagua)
    throw Error(ErrorCode::invalid_argument, "--jagua-out needs a jagua-rs/sparrow instance (the solution names its instance file)");
  const certify::Layout& L = r.layout;
  auto placed_items = [&](size_t bin) {
    OrderedJson a = OrderedJson::array();
    for (const PlacedPart& p : r.placements) {
      if (p.container != bin) continue;
      OrderedJson o = OrderedJson::object();
      o["item_id"] = std::stol(L.items[p.item].id);
      OrderedJson t = OrderedJson::object();
      t["rotation"] = jnum(p.rotation_deg);
      t["translation"] = OrderedJson::array({jnum(p.translation.x), jnum(p.translation.y)});
      o["transformation"] = std::move(t);
      a.push_back(std::move(o));
    }
    return a;
  };
  OrderedJson d = OrderedJson::object();
  d["instance"] = std::filesystem::absolute(inst.layout.instance_path).lexically_normal().string();
  if (r.kind == certify::LayoutKind::strip) {
    d["strip_width"] = jnum(*L.strip_width);
    OrderedJson lay = OrderedJson::object();
    lay["container_id"] = 0;
    lay["placed_items"] = placed_items(0);
    lay["density"] = to_double(*r.density);
    d["layout"] = std::move(lay);
    d["density"] = to_double(*r.density);
  } else {
    OrderedJson lays = OrderedJson::array();
    for (size_t b = 0; b < L.containers.size(); ++b) {
      OrderedJson lay = OrderedJson::object();
      lay["container_id"] = std::stol(L.containers[b].id);
      lay["placed_items"] = placed_items(b);
      lays.push_back(std::move(lay));
    }
    d["layouts"] = std::move(lays);
    d["density"] = to_double(r.utilization);
  }
  d["run_time_sec"] = 0;
  return unmark(dump(d));
}

void write_svg(const NestResult& r, const std::string& path) {
  svg::SvgDocument doc("nest " + r.layout.name + ": " + std::to_string(r.placements.size()) + " placed, U = " + packoracle::to_string(r.utilization));
  // bins side by side: bin b shifted right by the running width + a gap
  std::vector<Point2> shift;
  Rational x = 0;
  for (const certify::Container& c : r.layout.containers) {
    const Box2 b = bounding_box(c.shape);
    shift.push_back({x - b.min.x, Rational(0)});
    x += (b.max.x - b.min.x) * Rational(11, 10);
  }
  doc.begin_layer("container");
  for (size_t b = 0; b < r.layout.containers.size(); ++b)
    doc.add_polygon(translated(r.layout.containers[b].shape, shift[b]), svg::Style::face("#dddddd", 0.5));
  doc.begin_layer("parts");
  for (size_t i = 0; i < r.placements.size(); ++i) {
    const PlacedPart& p = r.placements[i];
    doc.add_polygon(translated(p.placed, shift[p.container]), svg::Style::face(p.dimension < 2 ? "#2e9d4a" : "#4a7fc1", 0.45),
                    std::to_string(i));
  }
  doc.add_legend(svg::LegendKind::face, svg::Style::face("#4a7fc1", 0.45), "placed (p* interior of F's 2D part)");
  doc.add_legend(svg::LegendKind::face, svg::Style::face("#2e9d4a", 0.45), "placed at a lower-dimensional p* (slot / exact fit)");
  doc.add_note("certificate: " + std::string(certify::to_string(r.report.verdict)) + ", unplaced: " + std::to_string(r.unplaced.size()));
  if (r.strip_length) doc.add_note("strip length " + packoracle::to_string(*r.strip_length));
  doc.write(path);
}

}  // namespace packoracle::nest
