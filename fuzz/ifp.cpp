// fuzz_ifp — ifp(S, B) on small decoded polygons (§1.3; issue #13). Invariant: at every probe point p
// (decoded points, the region's vertices, segment ends and midpoints, isolated points, differences
// s_i − b_j) contains_point(IFP, p) equals contains(S, B+p), the direct exact containment test.
#include "fuzz/fuzz_common.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"

using namespace packoracle;

namespace {
void region_probes(const Region& r, std::vector<Point2>& out) {
  for (const Polygon& f : r.faces)
    for (size_t i = 0; i < f.outer.size() && i < 4; ++i) out.push_back(f.outer[i]);
  for (const Segment2& s : r.edges) {
    out.push_back(s.a);
    out.push_back({(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2});
  }
  for (const Point2& p : r.points) out.push_back(p);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    const Polygon s = fuzz::polygon(in, 10, 7, true);
    const Polygon b = fuzz::polygon(in, 4, 4, true);
    const Region r = ifp(s, b);
    std::vector<Point2> probes;
    for (int k = 0; k < 6 && !in.empty(); ++k) probes.push_back(fuzz::point(in, 10, 4));
    region_probes(r, probes);
    for (size_t i = 0; i < s.outer.size() && i < 3; ++i)
      for (size_t j = 0; j < b.outer.size() && j < 3; ++j)
        probes.push_back({s.outer[i].x - b.outer[j].x, s.outer[i].y - b.outer[j].y});
    if (probes.size() > 40) probes.resize(40);
    for (const Point2& p : probes)
      FUZZ_CHECK(contains_point(r, p) == contains(s, translated(b, p)), "IFP membership differs from contains(S, B+p)");
  });
}
