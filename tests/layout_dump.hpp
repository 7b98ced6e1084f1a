// Every field of a certify::Layout as text: the comparison of two layout readers (the direct
// sparrow reader against the DOM reader: tests/certify2d/prop_sparrow_reader.cpp and
// fuzz/layout_harness.hpp). Exact rationals as "p/q".
#pragma once
#include <string>

#include "packoracle/layout_formats.hpp"

namespace packoracle::test {

inline std::string ring_text(const Ring& r) {
  std::string s;
  for (const Point2& p : r) s += "(" + to_string(p.x) + "," + to_string(p.y) + ")";
  return s;
}

inline std::string poly_text(const Polygon& p) {
  std::string s = ring_text(p.outer);
  for (const Ring& h : p.holes) s += " hole " + ring_text(h);
  return s;
}

inline std::string layout_dump(const certify::Layout& L) {
  using namespace certify;
  std::string s = L.name + "|" + L.format + "|" + std::to_string(static_cast<int>(L.kind)) + "|" + L.instance_path + "|" +
                  std::to_string(static_cast<int>(L.demand_rule)) + "|" + (L.max_total_items ? std::to_string(*L.max_total_items) : "-") +
                  "|" + (L.strip_width ? to_string(*L.strip_width) : "-") + "|" + (L.strip_height ? to_string(*L.strip_height) : "-") + "\n";
  for (const ItemType& t : L.items) {
    s += "item " + t.id + " " + std::to_string(t.demand) + " " + poly_text(t.shape) + " q=" + (t.min_quality ? std::to_string(*t.min_quality) : "-");
    if (t.orientations)
      for (const Rational& o : *t.orientations) s += " o" + to_string(o);
    else s += " any";
    s += "\n";
  }
  for (const Container& c : L.containers)
    s += "container " + c.id + " " + poly_text(c.shape) + " " + std::to_string(c.zones.size()) + " " + std::to_string(c.stock) + " " +
         std::to_string(c.is_rectangle) + "\n";
  for (const Placement& p : L.placements)
    s += "placed " + std::to_string(p.item) + " " + to_string(p.rotation_deg) + " " + to_string(p.translation.x) + " " +
         to_string(p.translation.y) + " " + std::to_string(p.container) + " " + (p.placed ? poly_text(*p.placed) : "-") + "\n";
  for (const Claim& c : L.claims) s += "claim " + c.name + "=" + c.text + " @" + c.source + "\n";
  return s;
}

}  // namespace packoracle::test
