// bench_nest (issue #8 benchmark): the exact nester (nest::nest, K = 1, certificate included)
// against a float NFP-BLF peer with the seed's design, in the same process on the same instances:
//   * peer: coordinates rounded to the integer grid 10^k (default k = 3), NFPs by Clipper1's
//     integer MinkowskiSum (+ the two translated copies that fill the interior, as bench_nfp),
//     F = IFP box − ∪ NFP by Clipper's regularized difference, p* = lexicographic (x, y) minimum
//     of the result's vertices, rotations compared by the placed box corner; same order (area
//     descending) and the same strip rule as nest; part holes ignored (as jagua-rs does).
//   * the peer's layout (translations = its integer point / 10^k, the exact item shapes) is then
//     certified exactly: how many of its layouts fail, and with how many overlapping pairs.
// Usage: bench_nest [--instances a,b,...] [--grid-exp k]. Prints a Markdown table.
#include <polyclipping/clipper.hpp>

#include <cstring>
#include <iostream>

#include "benchmarks/esicup.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest_json.hpp"

using namespace packoracle;

namespace {

using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

Path to_path(const Ring& r, const Rational& scale) {
  Path out;
  for (const Point2& p : r) {
    const Rational x = p.x * scale, y = p.y * scale;
    // nearest integer (the peer's grid)
    mpz_class xi, yi;
    const Rational hx = x + Rational(1, 2), hy = y + Rational(1, 2);
    mpz_fdiv_q(xi.get_mpz_t(), hx.get_num_mpz_t(), hx.get_den_mpz_t());
    mpz_fdiv_q(yi.get_mpz_t(), hy.get_num_mpz_t(), hy.get_den_mpz_t());
    out.push_back(IntPoint(xi.get_si(), yi.get_si()));
  }
  return out;
}

Paths clipper_nfp(const Path& a, const Path& minus_b) {
  Paths sum;
  ClipperLib::MinkowskiSum(minus_b, a, sum, true);
  Path sa = a, sb = minus_b;
  for (auto& p : sa) p.X += minus_b[0].X, p.Y += minus_b[0].Y;
  for (auto& p : sb) p.X += a[0].X, p.Y += a[0].Y;
  ClipperLib::Clipper c;
  c.AddPaths(sum, ClipperLib::ptSubject, true);
  c.AddPath(sa, ClipperLib::ptClip, true);
  c.AddPath(sb, ClipperLib::ptClip, true);
  Paths out;
  c.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

struct PeerResult {
  certify::Layout layout;
  double ms = 0;
  long placed = 0;
};

PeerResult float_peer(const certify::Layout& inst, long long grid) {
  const auto t0 = bench::Clock::now();
  const Rational S(static_cast<long>(grid));
  const long long H = static_cast<long long>(to_double(*inst.strip_height * S) + 0.0) ;  // floor of the scaled height
  PeerResult res;
  res.layout = inst;
  for (certify::ItemType& t : res.layout.items) t.demand = 0;
  struct Obs {
    Path path;
  };
  std::vector<Obs> placed;
  long long max_x = 0;  // (exact strip length is recomputed below)
  std::vector<size_t> types(inst.items.size());
  for (size_t i = 0; i < types.size(); ++i) types[i] = i;
  std::stable_sort(types.begin(), types.end(), [&](size_t a, size_t b) { return area(inst.items[a].shape) > area(inst.items[b].shape); });
  long long big = 0;
  for (const certify::ItemType& t : inst.items) {
    const Box2 b = bounding_box(t.shape);
    big += static_cast<long long>(to_double((b.max.x - b.min.x + b.max.y - b.min.y) * S) + 2) * t.demand;
  }
  for (size_t t : types)
    for (long c = 0; c < inst.items[t].demand; ++c) {
      const certify::ItemType& it = inst.items[t];
      std::vector<Rational> rots = it.orientations ? *it.orientations : std::vector<Rational>{0, 90, 180, 270};
      bool have = false;
      IntPoint best_key, best_p;
      Rational best_rot;
      for (const Rational& deg : rots) {
        const Rational q = deg / 90;
        if (q.get_den() != 1) continue;  // the peer handles quarter turns only
        const Polygon shape = rotated_quarter_turns(it.shape, static_cast<int>(q.get_num().get_si() % 4));
        const Path b = to_path(shape.outer, S);
        long long bx0 = b[0].X, by0 = b[0].Y, bx1 = b[0].X, by1 = b[0].Y;
        for (const IntPoint& p : b) bx0 = std::min(bx0, p.X), bx1 = std::max(bx1, p.X), by0 = std::min(by0, p.Y), by1 = std::max(by1, p.Y);
        const long long xl = -bx0, xr = big - bx1, yl = -by0, yr = H - by1;  // the whole strip (a fixed sheet, as the seed)
        if (xl > xr || yl > yr) continue;
        Path ifp{{xl, yl}, {xr, yl}, {xr, yr}, {xl, yr}};
        Path minus_b = b;
        for (auto& p : minus_b) p.X = -p.X, p.Y = -p.Y;
        ClipperLib::Clipper clip;
        clip.AddPath(ifp, ClipperLib::ptSubject, true);
        for (const Obs& o : placed) {
          Paths n = clipper_nfp(o.path, minus_b);
          clip.AddPaths(n, ClipperLib::ptClip, true);
        }
        Paths f;
        clip.Execute(ClipperLib::ctDifference, f, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        bool found = false;
        IntPoint p0;
        for (const Path& r : f)
          for (const IntPoint& v : r)
            if (!found || v.X < p0.X || (v.X == p0.X && v.Y < p0.Y)) p0 = v, found = true;
        if (!found) continue;
        const IntPoint key(p0.X + bx0, p0.Y + by0);
        if (!have || key.X < best_key.X || (key.X == best_key.X && key.Y < best_key.Y)) have = true, best_key = key, best_p = p0, best_rot = deg;
      }
      if (!have) continue;
      const Rational q = best_rot / 90;
      const Polygon shape = rotated_quarter_turns(it.shape, static_cast<int>(q.get_num().get_si() % 4));
      Path b = to_path(shape.outer, S);
      for (auto& p : b) p.X += best_p.X, p.Y += best_p.Y, max_x = std::max(max_x, p.X);
      placed.push_back({b});
      certify::Placement pl;
      pl.item = t;
      pl.rotation_deg = best_rot;
      pl.translation = Point2{Rational(static_cast<long>(best_p.X)) / S, Rational(static_cast<long>(best_p.Y)) / S};
      res.layout.placements.push_back(pl);
      ++res.layout.items[t].demand;
      ++res.placed;
    }
  res.ms = bench::ms_since(t0);
  // the exact strip: the max x of the exact placed parts
  Rational len = 1;
  bool any = false;
  for (const certify::Placement& pl : res.layout.placements) {
    const Polygon shape = rotated_quarter_turns(inst.items[pl.item].shape, static_cast<int>(Rational(pl.rotation_deg / 90).get_num().get_si() % 4));
    const Box2 bb = bounding_box(translated(shape, pl.translation));
    if (!any || bb.max.x > len) len = bb.max.x, any = true;
  }
  res.layout.strip_width = len;
  res.layout.containers.clear();
  certify::Container c;
  c.id = "strip";
  c.shape = make_polygon({{0, 0}, {len, 0}, {len, *inst.strip_height}, {0, *inst.strip_height}}, {});
  c.is_rectangle = true;
  res.layout.containers.push_back(c);
  return res;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names = {"albano", "blaz1", "dagli", "fu", "jakobs1", "jakobs2", "mao", "marques", "shapes0", "shapes1", "shirts", "swim", "trousers"};
  int grid_exp = 3;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--instances") && i + 1 < argc) names = bench::split_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--grid-exp") && i + 1 < argc) grid_exp = std::stoi(argv[++i]);
    else {
      std::cerr << "usage: bench_nest [--instances a,b,...] [--grid-exp k]\n";
      return 2;
    }
  }
  long long grid = 1;
  for (int k = 0; k < grid_exp; ++k) grid *= 10;
  std::cout << "# bench_nest: exact nester (K = 1, certificate included) vs float NFP-BLF peer (Clipper1, grid 10^" << grid_exp << ")\n\n";
  std::cout << "| instance | parts | exact ms | exact placed | exact density | peer ms | peer placed | peer density (exact) | peer verdict | peer overlapping pairs | exact/peer time |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int peer_invalid = 0, n = 0;
  for (const std::string& name : names) {
    const std::string path = bench::data_root() + "/esicup/instances/spp/" + name + ".json";
    const nest::Instance in = nest::read_instance(path, certify::InputFormat::automatic, NumberModel::decimal);
    long parts = 0;
    for (const auto& t : in.layout.items) parts += t.demand;
    const auto t0 = bench::Clock::now();
    const nest::NestResult ex = nest::nest(in.layout, {});
    const double ems = bench::ms_since(t0);
    const PeerResult peer = float_peer(in.layout, grid);
    const certify::Report rep = certify::certify(peer.layout, {});
    const bool bad = rep.verdict != certify::Verdict::feasible;
    peer_invalid += bad;
    ++n;
    const Rational pd = rep.metrics.strip ? rep.metrics.strip->density : Rational(0);
    std::cout << "| " << name << " | " << parts << " | " << bench::fmt(ems, 0) << " | " << ex.placements.size() << " | "
              << bench::fmt(to_double(*ex.density), 4) << " | " << bench::fmt(peer.ms, 0) << " | " << peer.placed << " | "
              << bench::fmt(to_double(pd), 4) << " | " << certify::to_string(rep.verdict) << " | " << rep.overlapping_pairs << " | "
              << bench::fmt(ems / std::max(1e-9, peer.ms), 2) << " |\n";
    std::cout.flush();
  }
  std::cout << "\npeer layouts failing exact certification: " << peer_invalid << " / " << n << "\n";
}
