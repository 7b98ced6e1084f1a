// Exact equality of two Regions as closed sets (used by the nest2d tests): faces by exact
// symmetric difference = ∅ (Booleans), segments and points exactly, after canonical ordering.
#pragma once
#include "packoracle/booleans.hpp"
#include "packoracle/region.hpp"

namespace packoracle::test {

inline bool same_region(Region a, Region b) {
  canonicalize(a);
  canonicalize(b);
  if (a.edges.size() != b.edges.size() || a.points != b.points) return false;
  for (size_t i = 0; i < a.edges.size(); ++i)
    if (a.edges[i].a != b.edges[i].a || a.edges[i].b != b.edges[i].b) return false;
  if (a.faces.empty() != b.faces.empty()) return false;
  return a.faces.empty() || (difference(a.faces, b.faces).empty() && difference(b.faces, a.faces).empty());
}

}  // namespace packoracle::test
