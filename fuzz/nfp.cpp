// fuzz_nfp — nfp(A, B) on small decoded polygons (§1.2; issue #13). Invariant: at every probe point p
// (decoded points, closure vertices, crack points and midpoints, vertex differences a_i − b_j where
// touching happens) in_overlap_locus(NFP, p) equals "A and B+p overlap", decided independently by the
// exact Boolean intersection area (> 0) AND by the direct predicate interiors_overlap (both must
// agree); and every overlapping p lies in the closure.
#include "fuzz/fuzz_common.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"

using namespace packoracle;

namespace {
bool in_closure(const Nfp& n, const Point2& p) {
  for (const Polygon& f : n.closure)
    if (locate(p, f) != Location::outside) return true;
  return false;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    const Polygon a = fuzz::polygon(in, 8, 6, true);
    const Polygon b = fuzz::polygon(in, 6, 5, true);
    const Nfp n = nfp(a, b);
    std::vector<Point2> probes;
    for (int k = 0; k < 6 && !in.empty(); ++k) probes.push_back(fuzz::point(in, 8, 7));
    for (const Polygon& f : n.closure)
      for (size_t i = 0; i < f.outer.size() && i < 4; ++i) probes.push_back(f.outer[i]);
    for (const Point2& p : n.crack_points) probes.push_back(p);
    for (const Segment2& s : n.crack_edges) probes.push_back({(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2});
    for (size_t i = 0; i < a.outer.size() && i < 3; ++i)
      for (size_t j = 0; j < b.outer.size() && j < 3; ++j)
        probes.push_back({a.outer[i].x - b.outer[j].x, a.outer[i].y - b.outer[j].y});
    if (probes.size() > 40) probes.resize(40);
    for (const Point2& p : probes) {
      const Polygon bp = translated(b, p);
      const bool by_area = intersection_area(a, bp) > 0;
      const bool by_predicate = interiors_overlap(a, bp).has_value();
      FUZZ_CHECK(by_area == by_predicate, "Boolean area and interiors_overlap disagree");
      FUZZ_CHECK(in_overlap_locus(n, p) == by_area, "in_overlap_locus differs from the direct overlap test");
      if (by_area) FUZZ_CHECK(in_closure(n, p), "an overlapping probe point lies outside the NFP closure");
    }
  });
}
