// fuzz/fuzz_common.cpp — the byte decoders of fuzz_common.hpp.
#include "fuzz/fuzz_common.hpp"

#include <algorithm>
#include <cmath>

namespace fuzz {

using packoracle::Point2;
using packoracle::Rational;
using packoracle::Ring;

Ring ring(Bytes& in, long span, int max_n, const Point2& offset) {
  const int n = static_cast<int>(in.range(3, max_n));
  Ring r;
  for (int i = 0; i < n; ++i) r.push_back(Point2{in.coord(span) + offset.x, in.coord(span) + offset.y});
  double cx = 0, cy = 0;
  for (const Point2& p : r) cx += p.x.get_d(), cy += p.y.get_d();
  cx /= n, cy /= n;
  if (in.byte() % 4 != 0)  // usually star-shaped about the mean; otherwise in input order
    std::stable_sort(r.begin(), r.end(), [&](const Point2& a, const Point2& b) {
      return std::atan2(a.y.get_d() - cy, a.x.get_d() - cx) < std::atan2(b.y.get_d() - cy, b.x.get_d() - cx);
    });
  return r;
}

packoracle::Polygon polygon(Bytes& in, long span, int max_n, bool allow_hole, const Point2& offset) {
  Ring outer = ring(in, span, max_n, offset);
  std::vector<Ring> holes;
  if (allow_hole && in.byte() % 4 == 0) holes.push_back(ring(in, span, 4, offset));
  return packoracle::make_polygon(std::move(outer), std::move(holes));
}

Point2 point(Bytes& in, long span, long pad) {
  return Point2{in.coord(span + 2 * pad) - pad, in.coord(span + 2 * pad) - pad};
}

}  // namespace fuzz
