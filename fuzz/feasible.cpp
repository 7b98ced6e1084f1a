// fuzz_feasible — feasible_set on small decoded problems (§1.4–1.5; issue #13). Invariants, σ = 0: at
// every probe point p, p ∈ F iff contains(S, B+p) and no obstacle's interior meets B+p (direct exact
// predicates, no Minkowski sums); the bottom-left point lies in F and no probe in F is lower-left of
// it; F is empty iff there is no bottom-left point. σ > 0: every probe in F keeps clearance ≥ σ to
// every obstacle and lies in S (soundness; F may be a conservative subset), undecided means F empty.
#include "fuzz/fuzz_common.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"

using namespace packoracle;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 320) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    FeasibleProblem pb;
    pb.sheet = fuzz::polygon(in, 10, 6, true);
    const int nobs = static_cast<int>(in.range(0, 2));
    for (int i = 0; i < nobs; ++i) pb.obstacles.push_back(fuzz::polygon(in, 6, 4, false, fuzz::point(in, 6, 0)));
    pb.moving = fuzz::polygon(in, 3, 4, false);
    if (in.byte() % 4 == 0) pb.clearance = ratio(in.range(1, 4), 4);
    const FeasibleResult res = feasible_set(pb);
    const Region& f = res.feasible;
    FUZZ_CHECK(f.empty() == !res.bottom_left, "bottom-left present iff F non-empty");
    if (!res.decided) FUZZ_CHECK(f.empty() && pb.clearance > 0, "undecided with a non-empty F or σ = 0");
    if (res.bottom_left) FUZZ_CHECK(contains_point(f, *res.bottom_left), "bottom-left point not in F");
    std::vector<Point2> probes;
    for (int k = 0; k < 6 && !in.empty(); ++k) probes.push_back(fuzz::point(in, 10, 3));
    for (const Polygon& face : f.faces)
      for (size_t i = 0; i < face.outer.size() && i < 4; ++i) probes.push_back(face.outer[i]);
    for (const Segment2& s : f.edges) probes.push_back({(s.a.x + s.b.x) / 2, (s.a.y + s.b.y) / 2});
    for (const Point2& p : f.points) probes.push_back(p);
    if (res.bottom_left) probes.push_back(*res.bottom_left);
    if (probes.size() > 30) probes.resize(30);
    const Rational s2 = pb.clearance * pb.clearance;
    for (const Point2& p : probes) {
      const Polygon bp = translated(pb.moving, p);
      const bool in_f = contains_point(f, p);
      if (in_f && res.bottom_left) FUZZ_CHECK(!bottom_left_less(p, *res.bottom_left), "a point of F is lower-left of bottom_left");
      if (pb.clearance == 0) {
        bool ok = contains(pb.sheet, bp);
        for (const Polygon& o : pb.obstacles) ok = ok && !interiors_overlap(o, bp);
        FUZZ_CHECK(in_f == ok, "F membership differs from the direct test (σ = 0)");
      } else if (in_f) {
        FUZZ_CHECK(contains(pb.sheet, bp), "σ > 0: a point of F puts B outside S");
        for (const Polygon& o : pb.obstacles) FUZZ_CHECK(clearance2(o, bp) >= s2, "σ > 0: a point of F is too close to an obstacle");
      }
    }
  });
}
