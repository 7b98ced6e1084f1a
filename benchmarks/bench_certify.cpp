// bench_certify — `certify` (exact) against a floating-point GEOS checker on the same layouts,
// measured in the same run (issue #3; figures recorded in docs/certify2d.md "Benchmarks").
//   1. all sparrow solutions in esicup/solutions (exact_check.csv lists them);
//   2. scaling on synthetic grids of 10², 10³, 10⁴ items (touching unit squares; diamonds with
//      decimal coordinates whose boxes overlap but whose interiors keep a gap).
// The GEOS checker: sort-and-sweep on envelopes (same broad phase), GEOSIntersects per candidate
// pair, then GEOSArea(GEOSIntersection) > 0 for overlap, GEOSCoveredBy for containment.
// Parsing is timed on BOTH sides (issue #12 goal B): packoracle reads the files with read_layouts
// (exact text); the GEOS peer reads the same solution + instance JSON with nlohmann's own double
// parser (binary32: each double rounded to float), builds its geometries in binary64 (rotation by
// cos/sin of the angle, then translation, as a float packer does) and then checks them.
// The scaling rows run each side in a child process (`bench_certify --one LAYOUT COLS ROWS SIDE`)
// so that its peak resident memory (getrusage ru_maxrss) is its own.
// Usage: bench_certify [DATA_ROOT [--sparrow-only]]. Times are process CPU seconds (one thread).
#include <geos_c.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "packoracle/certify2d.hpp"
#include "packoracle/json_io.hpp"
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

// The double-precision peer: sort-and-sweep on envelopes, GEOSIntersects, area of the intersection,
// prepared covers for containment. Takes ownership of the geometries.
GeosResult geos_check(GEOSContextHandle_t h, std::vector<GEOSGeometry*> g, GEOSGeometry* c) {
  GeosResult r;
  const size_t n = g.size();
  struct Env {
    double x0, y0, x1, y1;
  };
  std::vector<Env> env(n);
  for (size_t i = 0; i < n; ++i) {
    double x0, y0, x1, y1;
    GEOSGeom_getXMin_r(h, g[i], &x0);
    GEOSGeom_getYMin_r(h, g[i], &y0);
    GEOSGeom_getXMax_r(h, g[i], &x1);
    GEOSGeom_getYMax_r(h, g[i], &y1);
    env[i] = {x0, y0, x1, y1};
  }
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

GeosResult geos_check(GEOSContextHandle_t h, const std::vector<Polygon>& placed, const Polygon& container) {
  std::vector<GEOSGeometry*> g;
  for (const Polygon& p : placed) g.push_back(to_geos(h, p));
  return geos_check(h, std::move(g), to_geos(h, container));
}

// --- the GEOS peer's own reader: nlohmann → doubles → GEOS geometries ---------------------------
using DRing = std::vector<std::array<double, 2>>;
struct DShape {
  DRing outer;
  std::vector<DRing> holes;
};

double peer_number(const nlohmann::json& v, bool f32) {
  const double d = v.get<double>();
  return f32 ? static_cast<double>(static_cast<float>(d)) : d;
}
DRing peer_ring(const nlohmann::json& a, bool f32) {
  DRing r;
  r.reserve(a.size());
  for (const auto& p : a) r.push_back({peer_number(p[0], f32), peer_number(p[1], f32)});
  if (r.size() > 1 && r.front() == r.back()) r.pop_back();
  return r;
}
DShape peer_shape(const nlohmann::json& s, bool f32) {
  const std::string type = s.at("type").get<std::string>();
  const auto& d = s.at("data");
  DShape out;
  if (type == "simple_polygon") {
    out.outer = peer_ring(d, f32);
  } else if (type == "polygon") {
    out.outer = peer_ring(d.at("outer"), f32);
    if (d.contains("inner"))
      for (const auto& h : d["inner"]) out.holes.push_back(peer_ring(h, f32));
  } else if (type == "rectangle") {
    const double x0 = peer_number(d.at("x_min"), f32), y0 = peer_number(d.at("y_min"), f32);
    const double w = peer_number(d.at("width"), f32), hh = peer_number(d.at("height"), f32);
    out.outer = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + hh}, {x0, y0 + hh}};
  } else {
    throw std::runtime_error("peer: shape type " + type);
  }
  return out;
}
GEOSGeometry* geos_ring(GEOSContextHandle_t h, const DRing& r, double c, double s, double tx, double ty) {
  GEOSCoordSequence* q = GEOSCoordSeq_create_r(h, static_cast<unsigned>(r.size() + 1), 2);
  for (size_t i = 0; i <= r.size(); ++i) {
    const auto& v = r[i % r.size()];
    GEOSCoordSeq_setXY_r(h, q, static_cast<unsigned>(i), c * v[0] - s * v[1] + tx, s * v[0] + c * v[1] + ty);
  }
  return GEOSGeom_createLinearRing_r(h, q);
}
GEOSGeometry* geos_polygon(GEOSContextHandle_t h, const DShape& p, double c, double s, double tx, double ty) {
  std::vector<GEOSGeometry*> holes;
  for (const DRing& r : p.holes) holes.push_back(geos_ring(h, r, c, s, tx, ty));
  return GEOSGeom_createPolygon_r(h, geos_ring(h, p.outer, c, s, tx, ty), holes.data(), static_cast<unsigned>(holes.size()));
}
nlohmann::json peer_read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}
// Solution "instance" paths are relative to the data folder (esicup/): walk up from the solution.
std::string peer_instance_path(const std::string& solution, const std::string& rel) {
  for (std::filesystem::path d = std::filesystem::path(solution).parent_path(); !d.empty() && d != d.root_path(); d = d.parent_path())
    if (std::filesystem::exists(d / rel)) return (d / rel).string();
  throw std::runtime_error("peer: instance " + rel + " not found");
}
struct PeerLayout {
  std::vector<GEOSGeometry*> placed;
  GEOSGeometry* container = nullptr;
};
// A strip-packing sparrow solution (the 726 files are all "layout" with a strip).
PeerLayout peer_read_sparrow(GEOSContextHandle_t h, const std::string& path, bool f32) {
  const nlohmann::json sol = peer_read_json(path);
  const nlohmann::json inst = peer_read_json(peer_instance_path(path, sol.at("instance").get<std::string>()));
  std::vector<DShape> shapes(inst.at("items").size());
  for (const auto& it : inst["items"]) shapes.at(it.at("id").get<size_t>()) = peer_shape(it.at("shape"), f32);
  PeerLayout out;
  const double w = peer_number(sol.at("strip_width"), f32), ht = peer_number(inst.at("strip_height"), f32);
  out.container = geos_polygon(h, DShape{{{0, 0}, {w, 0}, {w, ht}, {0, ht}}, {}}, 1, 0, 0, 0);
  constexpr double kPi = 3.14159265358979323846;
  for (const auto& p : sol.at("layout").at("placed_items")) {
    const auto& tr = p.at("transformation");
    const double a = peer_number(tr.at("rotation"), f32) * kPi / 180;
    const auto& t = tr.at("translation");
    out.placed.push_back(geos_polygon(h, shapes.at(p.at("item_id").get<size_t>()), std::cos(a), std::sin(a),
                                      peer_number(t[0], f32), peer_number(t[1], f32)));
  }
  return out;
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


// The GEOS peer's copy of grid_layout, built directly in doubles (no exact layout in its process).
PeerLayout peer_grid(GEOSContextHandle_t h, long cols, long rows, bool diamonds) {
  PeerLayout out;
  const DShape shape = diamonds ? DShape{{{0.7, 0}, {1.4, 0.7}, {0.7, 1.4}, {0, 0.7}}, {}} : DShape{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}};
  const double w = diamonds ? 2 * cols + 1 : cols, ht = diamonds ? rows + 1 : rows;
  out.container = geos_polygon(h, DShape{{{0, 0}, {w, 0}, {w, ht}, {0, ht}}, {}}, 1, 0, 0, 0);
  for (long y = 0; y < rows; ++y)
    for (long x = 0; x < (diamonds ? 2 * cols : cols); ++x) {
      if (diamonds && (x + y) % 2) continue;
      out.placed.push_back(geos_polygon(h, shape, 1, 0, static_cast<double>(x), static_cast<double>(y)));
    }
  return out;
}

long max_rss_kb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Child mode: one side of one scaling row; prints "seconds maxrss_kb touching candidates verdict".
int run_one(const std::string& layout, long cols, long rows, const std::string& side) {
  const bool dia = layout == "diamonds";
  if (side == "exact") {
    const auto t0 = Clock::now();
    const Layout L = grid_layout(cols, rows, dia);
    Report r = certify::certify(L, Options{});
    const double te = seconds_since(t0);
    std::printf("%.3f %ld %ld %ld %s %zu\n", te, max_rss_kb(), r.touching_pairs, r.candidate_pairs, to_string(r.verdict), L.placements.size());
  } else {
    GEOSContextHandle_t h = GEOS_init_r();
    const auto t0 = Clock::now();
    PeerLayout P = peer_grid(h, cols, rows, dia);
    const size_t n = P.placed.size();
    GeosResult g = geos_check(h, std::move(P.placed), P.container);
    const double tg = seconds_since(t0);
    std::printf("%.3f %ld %ld %ld %s %zu\n", tg, max_rss_kb(), g.touching, 0L, g.overlapping || g.outside ? "infeasible" : "feasible", n);
    GEOS_finish_r(h);
  }
  return 0;
}

struct ChildRow {
  double seconds = -1;
  long rss_kb = 0, touching = 0, candidates = 0;
  std::string verdict;
  size_t items = 0;
};
ChildRow run_child(const char* self, const std::string& layout, long cols, long rows, const std::string& side) {
  const std::string cmd = std::string("'") + self + "' --one " + layout + " " + std::to_string(cols) + " " + std::to_string(rows) + " " + side;
  ChildRow r;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return r;
  char verdict[64] = {0};
  if (std::fscanf(f, "%lf %ld %ld %ld %63s %zu", &r.seconds, &r.rss_kb, &r.touching, &r.candidates, verdict, &r.items) != 6) r.seconds = -1;
  r.verdict = verdict;
  pclose(f);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--one") return run_one(argv[2], std::atol(argv[3]), std::atol(argv[4]), argv[5]);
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
    std::printf("sparrow solutions: %zu files; times are CPU seconds, parsing included on both sides\n", files.size());
    std::printf("  %-9s %-28s %9s %9s %9s %8s %11s %9s %9s\n", "reading", "checker", "parse [s]", "check [s]", "total [s]", "ratio",
                "infeasible", "overlaps", "touching");
    for (NumberModel model : {NumberModel::decimal, NumberModel::binary32}) {
      // packoracle: read_layouts (exact text) + certify
      const auto tp = Clock::now();
      std::vector<Layout> layouts;
      layouts.reserve(files.size());
      for (const std::string& f : files) {
        ReadRequest rq;
        rq.layout_path = f;
        rq.numbers = model;
        std::vector<Layout> one = read_layouts(rq);
        layouts.push_back(std::move(one.at(0)));
      }
      const double t_parse = seconds_since(tp);
      Options o;
      o.numbers = model;
      long ex_files = 0, ex_pairs = 0, ex_touch = 0;
      const auto t0 = Clock::now();
      for (const Layout& L : layouts) {
        Report r = certify::certify(L, o);
        ex_files += r.verdict != Verdict::feasible;
        ex_pairs += r.overlapping_pairs;
        ex_touch += r.touching_pairs;
      }
      const double t_exact = seconds_since(t0);
      // GEOS: nlohmann → doubles → geometries + check, file by file
      const bool f32 = model == NumberModel::binary32;
      long g_files = 0, g_pairs = 0, g_touch = 0;
      double t_gparse = 0, t_gcheck = 0;
      for (const std::string& f : files) {
        const auto t1 = Clock::now();
        PeerLayout P = peer_read_sparrow(h, f, f32);
        const auto t2 = Clock::now();
        GeosResult g = geos_check(h, std::move(P.placed), P.container);
        t_gcheck += seconds_since(t2);
        t_gparse += t2 - t1;
        g_files += g.overlapping > 0 || g.outside > 0;
        g_pairs += g.overlapping;
        g_touch += g.touching;
      }
      const double ex_total = t_parse + t_exact, g_total = t_gparse + t_gcheck;
      std::printf("  %-9s %-28s %9.3f %9.3f %9.3f %7.2fx %11ld %9ld %9ld\n", to_string(model), "packoracle certify (exact)", t_parse, t_exact,
                  ex_total, ex_total / g_total, ex_files, ex_pairs, ex_touch);
      std::printf("  %-9s %-28s %9.3f %9.3f %9.3f %7.2fx %11ld %9ld %9ld\n", to_string(model), "GEOS 3.11 (binary64)", t_gparse, t_gcheck,
                  g_total, 1.0, g_files, g_pairs, g_touch);
    }
  }
  GEOS_finish_r(h);
  if (argc > 2 && std::string(argv[2]) == "--sparrow-only") return 0;
  // --- 2. scaling (each side in its own process: peak memory) -------------------------------------
  std::printf("\nscaling (synthetic grids, layout built in the timed process; peak RSS of that process)\n");
  std::printf("  %-10s %8s %10s %10s %12s %12s %10s %12s %10s\n", "layout", "items", "exact [s]", "GEOS [s]", "exact RSS MB", "GEOS RSS MB",
              "touching", "GEOS touch", "cand.");
  for (const char* lay : {"squares", "diamonds"})
    for (auto [cols, rows] : {std::pair<long, long>{10, 10}, {40, 25}, {100, 100}, {400, 250}}) {
      const ChildRow e = run_child(argv[0], lay, cols, rows, "exact"), g = run_child(argv[0], lay, cols, rows, "geos");
      std::printf("  %-10s %8zu %10.3f %10.3f %12.1f %12.1f %10ld %12ld %10ld   verdict %s / %s\n", lay, e.items, e.seconds, g.seconds,
                  e.rss_kb / 1024.0, g.rss_kb / 1024.0, e.touching, g.touching, e.candidates, e.verdict.c_str(), g.verdict.c_str());
    }
  return 0;
}
