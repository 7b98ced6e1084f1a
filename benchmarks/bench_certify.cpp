// bench_certify — `certify` (exact) against a floating-point GEOS checker on the same layouts,
// measured in the same run (issue #3; figures recorded in docs/certify2d.md "Benchmarks").
//   1. all sparrow solutions in esicup/solutions (exact_check.csv lists them);
//   2. scaling on synthetic grids of 10², 10³, 10⁴ items (touching unit squares; diamonds with
//      decimal coordinates whose boxes overlap but whose interiors keep a gap).
// The GEOS checker: sort-and-sweep on envelopes (same broad phase), GEOSIntersects per candidate
// pair, then GEOSArea(GEOSIntersection) > 0 for overlap, GEOSCoveredBy for containment.
// Usage: bench_certify [DATA_ROOT]. Times are process CPU seconds (one thread).
#include <geos_c.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"

using namespace packoracle;
using namespace packoracle::certify;
// CPU time of the process (single-threaded run): robust to other load on the shared machine.
struct Clock {
  using time_point = double;
  static double now() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
};

namespace {

double seconds_since(double t0) { return Clock::now() - t0; }

struct GeosResult {
  long overlapping = 0, touching = 0, outside = 0;
};

GEOSGeometry* to_geos(GEOSContextHandle_t h, const Polygon& p) {
  auto ring = [&](const Ring& r) {
    GEOSCoordSequence* s = GEOSCoordSeq_create_r(h, static_cast<unsigned>(r.size() + 1), 2);
    for (size_t i = 0; i <= r.size(); ++i) {
      const Point2& v = r[i % r.size()];
      GEOSCoordSeq_setXY_r(h, s, static_cast<unsigned>(i), v.x.get_d(), v.y.get_d());
    }
    return GEOSGeom_createLinearRing_r(h, s);
  };
  std::vector<GEOSGeometry*> holes;
  for (const Ring& r : p.holes) holes.push_back(ring(r));
  return GEOSGeom_createPolygon_r(h, ring(p.outer), holes.data(), static_cast<unsigned>(holes.size()));
}

// The double-precision peer: the packer's view of the same placed polygons.
GeosResult geos_check(GEOSContextHandle_t h, const std::vector<Polygon>& placed, const Polygon& container) {
  GeosResult r;
  const size_t n = placed.size();
  std::vector<GEOSGeometry*> g(n);
  struct Env {
    double x0, y0, x1, y1;
  };
  std::vector<Env> env(n);
  for (size_t i = 0; i < n; ++i) {
    g[i] = to_geos(h, placed[i]);
    double x0, y0, x1, y1;
    GEOSGeom_getXMin_r(h, g[i], &x0);
    GEOSGeom_getYMin_r(h, g[i], &y0);
    GEOSGeom_getXMax_r(h, g[i], &x1);
    GEOSGeom_getYMax_r(h, g[i], &y1);
    env[i] = {x0, y0, x1, y1};
  }
  GEOSGeometry* c = to_geos(h, container);
  const GEOSPreparedGeometry* pc = GEOSPrepare_r(h, c);
  for (size_t i = 0; i < n; ++i)
    if (!GEOSPreparedCovers_r(h, pc, g[i])) ++r.outside;
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return env[a].x0 < env[b].x0; });
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    for (size_t oj = oi + 1; oj < n && env[order[oj]].x0 <= env[i].x1; ++oj) {
      const size_t j = order[oj];
      if (env[j].y0 > env[i].y1 || env[i].y0 > env[j].y1) continue;
      if (!GEOSIntersects_r(h, g[i], g[j])) continue;
      GEOSGeometry* x = GEOSIntersection_r(h, g[i], g[j]);
      double a = 0;
      if (x) GEOSArea_r(h, x, &a);
      if (a > 0) ++r.overlapping;
      else ++r.touching;
      if (x) GEOSGeom_destroy_r(h, x);
    }
  }
  GEOSPreparedGeom_destroy_r(h, pc);
  GEOSGeom_destroy_r(h, c);
  for (GEOSGeometry* x : g) GEOSGeom_destroy_r(h, x);
  return r;
}

Layout grid_layout(long cols, long rows, bool diamonds) {
  Layout L;
  L.format = "synthetic";
  L.kind = LayoutKind::strip;
  ItemType t;
  t.id = diamonds ? "diamond" : "sq";
  if (diamonds) {
    // "diamonds": |x−0.7|+|y−0.7| ≤ 0.7 on a checkerboard of unit cells — every neighbour's box
    // overlaps (broad-phase candidates) while the polygons keep a gap of 0.6/√2 (decimal text)
    auto q = [](const char* s) { return parse_exact(s); };
    t.shape = make_polygon({{q("0.7"), q("0")}, {q("1.4"), q("0.7")}, {q("0.7"), q("1.4")}, {q("0"), q("0.7")}}, {});
  } else {
    t.shape = make_polygon({{Rational(0), Rational(0)}, {Rational(1), Rational(0)}, {Rational(1), Rational(1)}, {Rational(0), Rational(1)}}, {});
  }
  t.demand = cols * rows;
  t.orientations = std::vector<Rational>{Rational(0)};
  L.items.push_back(t);
  L.strip_width = Rational(cols);
  L.strip_height = Rational(rows);
  Container c;
  c.id = "strip";
  c.shape = make_polygon({{Rational(0), Rational(0)}, {Rational(cols), Rational(0)}, {Rational(cols), Rational(rows)}, {Rational(0), Rational(rows)}}, {});
  c.is_rectangle = true;
  L.containers.push_back(c);
  if (diamonds) {
    L.strip_width = Rational(2 * cols + 1);
    L.strip_height = Rational(rows + 1);
    L.containers[0].shape = make_polygon({{Rational(0), Rational(0)}, {*L.strip_width, Rational(0)}, {*L.strip_width, *L.strip_height}, {Rational(0), *L.strip_height}}, {});
  }
  for (long y = 0; y < rows; ++y)
    for (long x = 0; x < (diamonds ? 2 * cols : cols); ++x) {
      if (diamonds && (x + y) % 2) continue;
      Placement p;
      p.item = 0;
      p.translation = {Rational(x), Rational(y)};
      L.placements.push_back(p);
    }
  return L;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : std::string(PACKORACLE_DATA_DEFAULT);
  GEOSContextHandle_t h = GEOS_init_r();
  // --- 1. sparrow solutions ---------------------------------------------------------------------
  const std::string sol = root + "/esicup/solutions";
  std::vector<std::string> files;
  {
    std::ifstream in(sol + "/exact_check.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const std::string f = line.substr(0, line.find(','));
      files.push_back(sol + "/" + f.substr(0, f.size() - 4) + ".solution.json");
    }
  }
  if (files.empty()) {
    std::printf("no data at %s (pass DATA_ROOT)\n", sol.c_str());
  } else {
    for (NumberModel model : {NumberModel::decimal, NumberModel::binary32}) {
      std::vector<Layout> layouts;
      const auto tp = Clock::now();
      for (const std::string& f : files) {
        ReadRequest rq;
        rq.layout_path = f;
        rq.numbers = model;
        layouts.push_back(read_layouts(rq).at(0));
      }
      const double t_parse = seconds_since(tp);
      Options o;
      o.numbers = model;
      long ex_files = 0, ex_pairs = 0, ex_touch = 0, placements = 0;
      std::vector<std::vector<Polygon>> placed;
      const auto t0 = Clock::now();
      for (const Layout& L : layouts) {
        Report r = certify::certify(L, o);
        ex_files += r.verdict != Verdict::feasible;
        ex_pairs += r.overlapping_pairs;
        ex_touch += r.touching_pairs;
        placements += static_cast<long>(L.placements.size());
        placed.push_back(std::move(r.figure.placed));
      }
      const double t_exact = seconds_since(t0);
      long g_files = 0, g_pairs = 0, g_touch = 0, g_out = 0;
      const auto t1 = Clock::now();
      for (size_t k = 0; k < layouts.size(); ++k) {
        GeosResult g = geos_check(h, placed[k], layouts[k].containers[0].shape);
        g_files += g.overlapping > 0 || g.outside > 0;
        g_pairs += g.overlapping;
        g_touch += g.touching;
        g_out += g.outside;
      }
      const double t_geos = seconds_since(t1);
      std::printf("sparrow solutions (%s reading): %zu files, %ld placements, parse %.3f s\n", to_string(model), layouts.size(),
                  placements, t_parse);
      std::printf("  %-28s %9s %12s %14s %14s %10s\n", "checker", "time [s]", "ms/file", "infeasible", "overlap pairs", "touching");
      std::printf("  %-28s %9.3f %12.3f %14ld %14ld %10ld\n", "packoracle certify (exact)", t_exact, 1e3 * t_exact / layouts.size(), ex_files,
                  ex_pairs, ex_touch);
      std::printf("  %-28s %9.3f %12.3f %14ld %14ld %10ld   (outside: %ld)\n", "GEOS 3.11 (binary64)", t_geos,
                  1e3 * t_geos / layouts.size(), g_files, g_pairs, g_touch, g_out);
    }
  }
  // --- 2. scaling -------------------------------------------------------------------------------------
  std::printf("\nscaling (synthetic grids; exact vs GEOS on the same polygons)\n");
  std::printf("  %-10s %8s %12s %12s %10s %12s %10s\n", "layout", "items", "exact [s]", "GEOS [s]", "touching", "GEOS touch", "cand.");
  for (bool dia : {false, true})
    for (auto [cols, rows] : {std::pair<long, long>{10, 10}, {40, 25}, {100, 100}}) {
      const Layout L = grid_layout(cols, rows, dia);
      const auto t0 = Clock::now();
      Report r = certify::certify(L, Options{});
      const double te = seconds_since(t0);
      const auto t1 = Clock::now();
      GeosResult g = geos_check(h, r.figure.placed, L.containers[0].shape);
      const double tg = seconds_since(t1);
      std::printf("  %-10s %8zu %12.3f %12.3f %10ld %12ld %10ld   verdict %s\n", dia ? "diamonds" : "squares", L.placements.size(), te, tg,
                  r.touching_pairs, g.touching, r.candidate_pairs, to_string(r.verdict));
    }
  GEOS_finish_r(h);
  return 0;
}
