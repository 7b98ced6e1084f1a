// Report -> JSON (issue #9; docs/certify2d.md §6). One writer per record type; the key order of
// every object is the documented schema and must stay byte-identical.
#include "packoracle/certify_json.hpp"

namespace packoracle::certify {

namespace {

OrderedJson point_double(const Point2& p) { return OrderedJson::array({to_double(p.x), to_double(p.y)}); }

OrderedJson to_json(const Enclosure& e) {
  OrderedJson j = OrderedJson::object();
  j["lower"] = packoracle::to_json(e.lower);
  j["upper"] = packoracle::to_json(e.upper);
  j["lower_double"] = to_double(e.lower);
  j["upper_double"] = to_double(e.upper);
  return j;
}

// `key` + `key_double` when exact, `key_enclosure` otherwise
void put_measure(OrderedJson& v, const std::string& key, const Measure& m) {
  if (const Rational* x = std::get_if<Rational>(&m)) {
    put_exact(v, key, *x);
  } else {
    v[key + "_enclosure"] = to_json(std::get<Enclosure>(m));
  }
}

void put_witness(OrderedJson& v, const Point2& w) {
  v["witness"] = packoracle::to_json(w);
  v["witness_double"] = point_double(w);
}

OrderedJson head(ViolationKind k) {
  OrderedJson v = OrderedJson::object();
  v["kind"] = to_string(k);
  return v;
}

void put_item(OrderedJson& v, size_t item, const std::string& id) {
  v["item"] = static_cast<long>(item);
  v["item_id"] = id;
}

void put_pair(OrderedJson& v, const std::array<size_t, 2>& items, const std::array<std::string, 2>& ids) {
  v["items"] = OrderedJson::array({static_cast<long>(items[0]), static_cast<long>(items[1])});
  v["item_ids"] = OrderedJson::array({ids[0], ids[1]});
}

OrderedJson to_json(const DemandViolation& d) {
  OrderedJson v = head(ViolationKind::demand);
  if (d.rule == DemandRule::exact) {
    v["item_id"] = d.item_id;
    v["demand"] = d.required;
  } else {
    v["rule"] = "at_most";
    v["available"] = d.required;
  }
  v["placed"] = d.placed;
  v["problem"] = d.missing() ? "missing" : "extra";
  return v;
}

OrderedJson to_json(const StockViolation& s) {
  OrderedJson v = head(ViolationKind::stock);
  v["bin_id"] = s.bin_id;
  v["stock"] = s.stock;
  v["used"] = s.used;
  return v;
}

OrderedJson to_json(const OrientationViolation& o) {
  OrderedJson v = head(ViolationKind::orientation);
  put_item(v, o.item, o.item_id);
  v["rotation"] = packoracle::to_json(o.rotation);
  v["rotation_mod_360"] = packoracle::to_json(o.rotation_mod_360);
  OrderedJson al = OrderedJson::array();
  for (const Rational& a : o.allowed) al.push_back(packoracle::to_json(a));
  v["allowed"] = std::move(al);
  return v;
}

OrderedJson to_json(const OutsideViolation& o) {
  OrderedJson v = head(ViolationKind::outside_container);
  put_item(v, o.item, o.item_id);
  if (o.bin) v["bin"] = static_cast<long>(*o.bin);
  put_measure(v, "area_outside", o.area_outside);
  put_witness(v, o.witness);
  return v;
}

OrderedJson to_json(const HoleViolation& h) {
  OrderedJson v = head(ViolationKind::in_hole);
  put_item(v, h.item, h.item_id);
  v["hole"] = static_cast<long>(h.hole);
  put_measure(v, "area", h.area);
  put_witness(v, h.witness);
  return v;
}

OrderedJson to_json(const ZoneViolation& z) {
  OrderedJson v = head(ViolationKind::quality_zone);
  put_item(v, z.item, z.item_id);
  v["zone"] = static_cast<long>(z.zone);
  v["zone_quality"] = z.zone_quality;
  v["min_quality"] = z.min_quality ? OrderedJson(*z.min_quality) : OrderedJson(nullptr);
  put_measure(v, "area", z.area);
  put_witness(v, z.witness);
  return v;
}

OrderedJson to_json(const MarginViolation& m) {
  OrderedJson v = head(ViolationKind::margin);
  put_item(v, m.item, m.item_id);
  put_measure(v, "distance2", m.distance2);
  v["margin2"] = packoracle::to_json(m.margin2);
  return v;
}

OrderedJson to_json(const OverlapViolation& o) {
  OrderedJson v = head(ViolationKind::overlap);
  put_pair(v, o.items, o.item_ids);
  put_measure(v, "area", o.area);
  put_witness(v, o.witness);
  return v;
}

OrderedJson to_json(const TouchingViolation& t) {
  OrderedJson v = head(ViolationKind::touching);
  put_pair(v, t.items, t.item_ids);
  if (t.contact) v["contact"] = packoracle::to_json(*t.contact);
  return v;
}

OrderedJson to_json(const ClearanceViolation& c) {
  OrderedJson v = head(ViolationKind::clearance);
  put_pair(v, c.items, c.item_ids);
  put_measure(v, "distance2", c.distance2);
  v["spacing2"] = packoracle::to_json(c.spacing2);
  return v;
}

OrderedJson to_json(const Violation& v) {
  return std::visit([](const auto& x) { return to_json(x); }, v);
}

// Schema of docs/certify2d.md §6: pair checks carry items + item_ids; item checks carry item, and
// item_id except quality_zone and margin.
OrderedJson to_json(const Undecided& u) {
  OrderedJson v = OrderedJson::object();
  v["check"] = to_string(u.check);
  if (u.items.size() == 2) {
    v["items"] = OrderedJson::array({static_cast<long>(u.items[0]), static_cast<long>(u.items[1])});
    v["item_ids"] = OrderedJson::array({u.item_ids[0], u.item_ids[1]});
  } else {
    v["item"] = static_cast<long>(u.items.at(0));
    if (u.check != UndecidedCheck::quality_zone && u.check != UndecidedCheck::margin) v["item_id"] = u.item_ids.at(0);
  }
  if (u.hole) v["hole"] = static_cast<long>(*u.hole);
  if (u.zone) v["zone"] = static_cast<long>(*u.zone);
  v["reason"] = u.reason;
  v["band"] = to_double(u.band);
  if (u.clearance2) v["clearance2_enclosure"] = to_json(*u.clearance2);
  return v;
}

OrderedJson to_json(const InexactRotation& r) {
  OrderedJson j = OrderedJson::object();
  j["item"] = static_cast<long>(r.item);
  j["item_id"] = r.item_id;
  j["rotation"] = packoracle::to_json(r.rotation);
  j["exact"] = false;
  j["reason"] = "cos/sin of a non-multiple of 90 degrees are irrational: MPFR enclosure";
  j["enclosure_width"] = to_double(r.enclosure_width);
  j["displacement_bound"] = to_double(r.displacement_bound);
  return j;
}

OrderedJson to_json(const Options& opt) {
  OrderedJson o = OrderedJson::object();
  o["numbers"] = packoracle::to_string(opt.numbers);
  o["touching"] = opt.touching == Touching::allowed ? "allowed" : "forbidden";
  o["spacing"] = packoracle::to_json(opt.spacing);
  o["margin"] = packoracle::to_json(opt.margin);
  o["mpfr_bits"] = opt.mpfr_bits;
  o["quality_zone_rule"] = "min_quality q may overlap zones of quality >= q; no min_quality: no zone; holes: none";
  return o;
}

OrderedJson to_json(const Checks& k) {
  OrderedJson c = OrderedJson::object();
  c["shapes_valid"] = to_string(k.shapes_valid);
  c["demand"] = to_string(k.demand);
  c["orientation"] = to_string(k.orientation);
  c["containment"] = to_string(k.containment);
  c["holes"] = to_string(k.holes);
  c["quality_zones"] = to_string(k.quality_zones);
  c["overlap"] = to_string(k.overlap);
  c["touching"] = to_string(k.touching);
  c["spacing"] = to_string(k.spacing);
  c["margin"] = to_string(k.margin);
  return c;
}

OrderedJson counts_json(const Report& r) {
  OrderedJson c = OrderedJson::object();
  c["overlapping_pairs"] = r.overlapping_pairs;
  c["container_violations"] = r.container_violations;
  c["hole_violations"] = r.hole_violations;
  c["zone_violations"] = r.zone_violations;
  c["clearance_violations"] = r.clearance_violations;
  c["demand_violations"] = r.demand_violations;
  c["orientation_violations"] = r.orientation_violations;
  c["undecided_checks"] = r.undecided_checks;
  c["candidate_pairs"] = r.candidate_pairs;
  return c;
}

OrderedJson to_json(const Metrics& m) {
  OrderedJson j = OrderedJson::object();
  j["placed_count"] = m.placed_count;
  put_exact(j, "placed_area", m.placed_area);
  j["container_area"] = packoracle::to_json(m.container_area);
  put_exact(j, "utilization", m.utilization);
  if (m.strip) {
    j["strip_length"] = packoracle::to_json(m.strip->length);
    j["strip_height"] = packoracle::to_json(m.strip->height);
    put_exact(j, "density", m.strip->density);
    j["used_length"] = m.strip->used_length ? packoracle::to_json(*m.strip->used_length) : OrderedJson(nullptr);
  } else {
    j["strip_length"] = nullptr;
    j["density"] = nullptr;
  }
  if (const Rational* x = std::get_if<Rational>(&m.max_overlap_area)) {
    j["max_overlap_area"] = packoracle::to_json(*x);
  } else {
    j["max_overlap_area"] = nullptr;
    j["max_overlap_area_enclosure"] = to_json(std::get<Enclosure>(m.max_overlap_area));
  }
  if (!m.union_area) {
    j["union_area"] = nullptr;
  } else if (const Rational* x = std::get_if<Rational>(&*m.union_area)) {
    j["union_area"] = packoracle::to_json(*x);
  } else {
    j["union_area"] = nullptr;
    j["union_area_enclosure"] = to_json(std::get<Enclosure>(*m.union_area));
  }
  j["contained_count"] = m.contained_count;
  return j;
}

OrderedJson to_json(const ClaimCheck& c) {
  OrderedJson j = OrderedJson::object();
  j["name"] = c.name;
  j["source"] = c.source;
  if (c.exact_value) {
    j["claimed"] = to_double(*c.claimed_value);
    j["claimed_text"] = c.text;
    put_exact(j, "exact", *c.exact_value);
    j["agrees_to_digits_given"] = c.agrees;
    j["digits"] = c.digits;
  } else {
    if (c.text.find('/') == std::string::npos) j["claimed"] = *c.claimed_count;
    else j["claimed"] = c.text;
    j["exact"] = *c.exact_count;
    j["agrees_to_digits_given"] = c.agrees;
  }
  if (!c.note.empty()) j["note"] = c.note;
  return j;
}

template <class T>
OrderedJson array_of(const std::vector<T>& xs) {
  OrderedJson a = OrderedJson::array();
  for (const T& x : xs) a.push_back(to_json(x));
  return a;
}

}  // namespace

OrderedJson to_json(const Report& r) {
  OrderedJson doc = OrderedJson::object();
  doc["verdict"] = to_string(r.verdict);
  if (!r.layout_name.empty()) doc["layout"] = r.layout_name;
  doc["format"] = r.format;
  doc["options"] = to_json(r.options);
  doc["checks"] = to_json(r.checks);
  doc["violations"] = array_of(r.violations);
  doc["undecided"] = array_of(r.undecided);
  doc["inexact_rotations"] = array_of(r.inexact_rotations);
  doc["touching_pairs"] = r.touching_pairs;
  doc["counts"] = counts_json(r);
  doc["metrics"] = to_json(r.metrics);
  doc["claims"] = array_of(r.claims);
  if (r.instance) doc["instance"] = *r.instance;
  return doc;
}

}  // namespace packoracle::certify
