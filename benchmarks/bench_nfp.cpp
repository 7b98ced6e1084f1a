// bench_nfp — exact NFP time per part pair on real ESICUP instances (issue #2, "Benchmarks"), against
// two peers measured in the same run on the same pairs:
//   * packoracle::nfp            exact closure + cracks (§1.2), the oracle's answer;
//   * CGAL::minkowski_sum_2      CGAL's default call (reduced convolution, Epeck), closure only,
//                                timed including the conversion of A and −B to CGAL polygons;
//   * ClipperLib::MinkowskiSum   Clipper1's integer Minkowski sum on coordinates scaled by 10^k to
//                                integers (the largest k with max |coordinate|·10^k ≤ 10^9 — it
//                                rounds the sum's intersection vertices to that grid), plus the
//                                union with A + (−B)_0 and (−B) + A_0 that fills the interior the
//                                boundary sweep leaves open: the usual way packers get A ⊕ (−B) from it.
// Pairs: A = item type i at 0°, B = item type j turned by r·90° (exact quarter turns), all (i, j, r)
// triples, or an evenly strided subset of --pairs of them per instance. Exact cross-check: the
// closure's area equals CGAL's area exactly (both exact); Clipper's area is compared in doubles.
//
// Usage: bench_nfp [--instances a,b,...] [--pairs N]      (data: $PACKORACLE_DATA/esicup/instances/spp)
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <cstring>
#include <iostream>

#include "benchmarks/esicup.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/nest2d.hpp"

using namespace packoracle;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using CPolygon = CGAL::Polygon_2<K>;
using CPwh = CGAL::Polygon_with_holes_2<K>;

namespace {

CPolygon to_cgal(const Ring& r) {
  CPolygon out;
  for (const Point2& p : r) out.push_back(K::Point_2(K::FT(p.x), K::FT(p.y)));
  return out;
}
CPwh to_cgal(const Polygon& p) {
  CPwh out(to_cgal(p.outer));
  for (const Ring& h : p.holes) out.add_hole(to_cgal(h));
  return out;
}
Rational exact_area(const CPwh& p) {
  K::FT a = p.outer_boundary().area();
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += h->area();  // holes are CW: negative
  return CGAL::exact(a);
}

// Smallest k ≤ 9 such that every coordinate times 10^k is an integer; -1 if none.
int integer_scale(const std::vector<bench::Item>& items) {
  for (int k = 0; k <= 9; ++k) {
    mpz_class s = 1;
    for (int i = 0; i < k; ++i) s *= 10;
    bool ok = true;
    for (const auto& it : items) {
      auto ring_ok = [&](const Ring& r) {
        for (const Point2& p : r) {
          const Rational x = p.x * s, y = p.y * s;
          if (x.get_den() != 1 || y.get_den() != 1) return false;
        }
        return true;
      };
      ok = ok && ring_ok(it.shape.outer);
      for (const Ring& h : it.shape.holes) ok = ok && ring_ok(h);
    }
    if (ok) return k;
  }
  return -1;
}

ClipperLib::Path to_clipper(const Ring& r, const mpz_class& scale) {
  ClipperLib::Path out;
  for (const Point2& p : r) {
    const Rational x = p.x * scale, y = p.y * scale;
    // exact when integral (integer_scale); otherwise rounded to nearest (the table says so)
    const mpz_class xi = x.get_num() / x.get_den(), yi = y.get_num() / y.get_den();
    out.push_back(ClipperLib::IntPoint(xi.get_si(), yi.get_si()));
  }
  return out;
}

// Clipper NFP: MinkowskiSum(pattern = −B, path = A, closed) ∪ (A + (−B)_0) ∪ ((−B) + A_0).
double clipper_nfp(const ClipperLib::Path& a, const ClipperLib::Path& minus_b, double& area_out) {
  const auto t0 = bench::Clock::now();
  ClipperLib::Paths sum;
  ClipperLib::MinkowskiSum(minus_b, a, sum, true);
  ClipperLib::Path shifted = a;
  for (auto& p : shifted) {
    p.X += minus_b[0].X;
    p.Y += minus_b[0].Y;
  }
  ClipperLib::Path shifted_b = minus_b;
  for (auto& p : shifted_b) {
    p.X += a[0].X;
    p.Y += a[0].Y;
  }
  ClipperLib::Clipper c;
  c.AddPaths(sum, ClipperLib::ptSubject, true);
  c.AddPath(shifted, ClipperLib::ptClip, true);
  c.AddPath(shifted_b, ClipperLib::ptClip, true);
  ClipperLib::Paths nfp;
  c.Execute(ClipperLib::ctUnion, nfp, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  const double ms = bench::ms_since(t0);
  double area = 0;
  for (const auto& p : nfp) area += ClipperLib::Area(p);
  area_out = area;
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names = {"albano", "blaz1",   "dagli",   "fu",    "jakobs1", "jakobs2",
                                    "mao",    "marques", "shapes0", "shirts", "swim",   "trousers"};
  size_t max_pairs = 40;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--instances") && i + 1 < argc) names = bench::split_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--pairs") && i + 1 < argc) max_pairs = std::stoul(argv[++i]);
    else {
      std::cerr << "usage: bench_nfp [--instances a,b,...] [--pairs N]\n";
      return 2;
    }
  }
  const std::string dir = bench::data_root() + "/esicup/instances/spp/";
  std::cout << "# bench_nfp: exact NFP per pair vs CGAL minkowski_sum_2 (Epeck) vs Clipper1 MinkowskiSum\n";
  std::cout << "# data: " << dir << ", up to " << max_pairs << " pairs per instance (A at 0°, B at 0/90/180/270°)\n\n";
  std::cout << "| instance | pairs | with cracks | packoracle nfp median / mean ms | CGAL minkowski_sum_2 median / mean ms "
               "| Clipper1 median / mean ms | nfp/CGAL (median) | nfp/Clipper (median) | CGAL area ≠ exact | "
               "Clipper max rel. area diff | scale |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bench::Stats all_exact, all_cgal, all_clip;
  size_t all_pairs = 0, all_cracks = 0, all_mismatch = 0, errors = 0;
  double all_rel = 0;
  for (const std::string& name : names) {
    bench::Instance inst;
    try {
      inst = bench::load_instance(dir + name + ".json");
    } catch (const std::exception& e) {
      std::cout << "| " << name << " | skipped: " << e.what() << " |\n";
      continue;
    }
    // Clipper rounds the intersection vertices of a non-convex sum to its integer grid, so packers
    // scale up: 10^k with k ≥ the exact scale and max |coordinate| · 10^k ≤ 10^9.
    const int k_exact = integer_scale(inst.items);
    Rational max_abs = 1;
    for (const auto& it : inst.items)
      for (const Point2& p : it.shape.outer) max_abs = std::max(max_abs, Rational(std::max(abs(p.x), abs(p.y))));
    int k = k_exact < 0 ? 6 : k_exact;
    mpz_class scale = 1;
    for (int i = 0; i < k; ++i) scale *= 10;
    while (max_abs * scale * 10 <= Rational(1000000000)) {
      scale *= 10;
      ++k;
    }
    const size_t m = inst.items.size(), total = m * m * 4;
    const size_t n = std::min(max_pairs, total);
    bench::Stats se, sc, sk;
    size_t cracks = 0, mismatch = 0;
    double max_rel = 0;
    for (size_t q = 0; q < n; ++q) {
      const size_t t = q * total / n;
      const size_t i = t / (m * 4), j = (t / 4) % m;
      const int r = static_cast<int>(t % 4);
      const Polygon& a = inst.items[i].shape;
      const Polygon b = rotated_quarter_turns(inst.items[j].shape, r);
      const Polygon mb = reflected(b);
      // packoracle (exact closure + cracks)
      auto t0 = bench::Clock::now();
      Nfp exact;
      try {
        exact = nfp(a, b);
      } catch (const std::exception& e) {
        ++errors;
        std::cerr << name << " pair (" << i << "," << j << "," << r * 90 << "): nfp failed: " << e.what() << "\n";
        continue;
      }
      se.add(bench::ms_since(t0));
      if (!exact.crack_edges.empty() || !exact.crack_points.empty()) ++cracks;
      const Rational exact_area_v = total_area(exact.closure);
      // CGAL default call
      t0 = bench::Clock::now();
      const CPwh cs = a.holes.empty() && mb.holes.empty()
                          ? CGAL::minkowski_sum_2(to_cgal(a.outer), to_cgal(mb.outer))
                          : CGAL::minkowski_sum_2(to_cgal(a), to_cgal(mb));
      sc.add(bench::ms_since(t0));
      if (exact_area(cs) != exact_area_v) ++mismatch;
      // Clipper1 (integers)
      const ClipperLib::Path ca = to_clipper(a.outer, scale), cmb = to_clipper(mb.outer, scale);
      double carea = 0;
      double ms = 0;
      int reps = 0;
      do {  // Clipper is fast: repeat to at least 1 ms of work, report the per-call time
        ms += clipper_nfp(ca, cmb, carea);
        ++reps;
      } while (ms < 1.0 && reps < 1000);
      sk.add(ms / reps);
      const double ea = to_double(exact_area_v) * to_double(Rational(scale * scale));
      const double rel_diff = std::fabs(carea - ea) / ea;
      if (a.holes.empty() && b.holes.empty()) max_rel = std::max(max_rel, rel_diff);
      if (rel_diff > 1e-6)  // more than the 10^9 grid explains
        std::cerr << name << " pair (" << i << "," << j << "," << r * 90 << "): Clipper area " << carea << " vs exact "
                  << ea << " (closure: " << exact.closure.size() << " polygon(s), "
                  << (exact.closure.empty() ? 0 : exact.closure[0].holes.size()) << " hole(s))\n";
    }
    all_pairs += se.v.size();
    all_cracks += cracks;
    all_mismatch += mismatch;
    all_rel = std::max(all_rel, max_rel);
    for (double x : se.v) all_exact.add(x);
    for (double x : sc.v) all_cgal.add(x);
    for (double x : sk.v) all_clip.add(x);
    char rel[32];
    std::snprintf(rel, sizeof rel, "%.1e", max_rel);
    std::cout << "| " << inst.name << " | " << se.v.size() << " | " << cracks << " | " << bench::fmt(se.median()) << " / "
              << bench::fmt(se.mean()) << " | " << bench::fmt(sc.median()) << " / " << bench::fmt(sc.mean()) << " | "
              << bench::fmt(sk.median(), 4) << " / " << bench::fmt(sk.mean(), 4) << " | "
              << bench::fmt(se.median() / sc.median(), 2) << " | " << bench::fmt(se.median() / sk.median(), 1) << " | "
              << mismatch << " | " << rel << " | 1e" << k << (k_exact < 0 ? " (rounded)" : "") << " |"
              << std::endl;
  }
  char rel[32];
  std::snprintf(rel, sizeof rel, "%.1e", all_rel);
  std::cout << "| **all** | " << all_pairs << " | " << all_cracks << " | " << bench::fmt(all_exact.median()) << " / "
            << bench::fmt(all_exact.mean()) << " | " << bench::fmt(all_cgal.median()) << " / "
            << bench::fmt(all_cgal.mean()) << " | " << bench::fmt(all_clip.median(), 4) << " / "
            << bench::fmt(all_clip.mean(), 4) << " | " << bench::fmt(all_exact.median() / all_cgal.median(), 2) << " | "
            << bench::fmt(all_exact.median() / all_clip.median(), 1) << " | " << all_mismatch << " | " << rel
            << " | |\n";
  if (errors) std::cout << "\n" << errors << " pair(s) failed in packoracle::nfp (see stderr)\n";
  return errors ? 1 : 0;
}
