// bench_nfp_scaling — growth of the exact NFP with the part size (issue #12 goal 1): star pairs with
// and without a hole, and a comb against a unit square, each case in a forked child with a time
// limit (a slow case does not block the table) and its peak memory (getrusage ru_maxrss of the
// child). Peer in the same run: CGAL::minkowski_sum_2 (reduced convolution, Epeck), closure only,
// in its own child too; and the same binary with every candidate piece classified
// (detail::nfp_of_set_classify_all, the crack recovery before issue #12: the BEFORE column of the same
// run; a row "differs" is printed if its output is not identical). The digest column (FNV-1a of the exact output: closure rings, crack edges,
// crack points) lets two builds be compared for byte-identical results. The nfp cell's phases
// (detail::NfpStats: CGAL closure, cut pass, piece / point classification) are printed beside it.
//
// Usage: bench_nfp_scaling [--sizes 50,100,...] [--limit SECONDS] [--cases star,star_hole,comb]
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

#include "benchmarks/esicup.hpp"
#include "packoracle/nest2d.hpp"
#include "src/nest2d/nest_internal.hpp"

using namespace packoracle;
using K = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

// The star of tests/cli/core.case.sh: n vertices alternating radius ro / ri, coordinates rounded to
// 6 decimals (read exactly as decimals); optionally the hole [−1, 1]².
Polygon star(int n, double ro, double ri, bool hole) {
  Ring r;
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n, rad = (i % 2) ? ri : ro;
    r.push_back({Rational(std::lround(rad * std::cos(a) * 1e6), 1000000),
                 Rational(std::lround(rad * std::sin(a) * 1e6), 1000000)});
  }
  std::vector<Ring> holes;
  if (hole) holes.push_back({{-1, -1}, {-1, 1}, {1, 1}, {1, -1}});
  return make_polygon(std::move(r), std::move(holes));
}

// A comb of t teeth [2i, 2i+1] × [0, 4] on the base [0, 2t−1] × [−1, 0]: 4t vertices, slots exactly
// 1 wide (a unit square slides in each: crack edges).
Polygon comb(int vertices) {
  const int t = std::max(2, vertices / 4);
  Ring r{{0, -1}, {2 * t - 1, -1}};
  for (int i = t - 1; i >= 0; --i) {
    r.push_back({2 * i + 1, 4});
    r.push_back({2 * i, 4});
    if (i > 0) {
      r.push_back({2 * i, 0});
      r.push_back({2 * i - 1, 0});
    }
  }
  return make_polygon(std::move(r), {});
}
Polygon unit_square() { return make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}); }

CGAL::Polygon_2<K> to_cgal(const Ring& r) {
  CGAL::Polygon_2<K> out;
  for (const Point2& p : r) out.push_back(K::Point_2(K::FT(p.x), K::FT(p.y)));
  return out;
}
CGAL::Polygon_with_holes_2<K> to_cgal(const Polygon& p) {
  CGAL::Polygon_with_holes_2<K> out(to_cgal(p.outer));
  for (const Ring& h : p.holes) out.add_hole(to_cgal(h));
  return out;
}

struct Digest {
  unsigned long long h = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;
  }
  void add(const Point2& p) {
    add(p.x.get_str());
    add(p.y.get_str());
  }
};
std::string digest(const std::vector<Polygon>& closure, const std::vector<Segment2>& edges,
                   const std::vector<Point2>& points) {
  Digest d;
  for (const Polygon& p : closure) {
    for (const Point2& q : p.outer) d.add(q);
    for (const Ring& h : p.holes) {
      d.add("h");
      for (const Point2& q : h) d.add(q);
    }
    d.add("p");
  }
  for (const Segment2& s : edges) {
    d.add(s.a);
    d.add(s.b);
  }
  d.add("|");
  for (const Point2& q : points) d.add(q);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", d.h);
  return buf;
}

// What a child reports through its pipe: seconds, output summary.
struct ChildOut {
  double seconds = -1;
  char info[200] = {0};
};
struct Run {
  bool finished = false;
  double seconds = -1, peak_mb = 0;
  std::string info;
};

// Runs job() in a forked child with a wall-clock limit; peak memory from wait4's rusage.
template <class Job>
Run run_child(Job job, double limit_s) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    ChildOut o;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string info = job();
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::snprintf(o.info, sizeof o.info, "%s", info.c_str());
    if (write(fd[1], &o, sizeof o) != static_cast<ssize_t>(sizeof o)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  struct rusage ru {};
  bool killed = false;
  while (true) {
    const pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit_s && !killed) {
      kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ChildOut o;
  if (!killed && WIFEXITED(status) && WEXITSTATUS(status) == 0 && read(fd[0], &o, sizeof o) == static_cast<ssize_t>(sizeof o)) {
    r.finished = true;
    r.seconds = o.seconds;
    r.info = o.info;
  }
  close(fd[0]);
  r.peak_mb = ru.ru_maxrss / 1024.0;
  return r;
}

std::string cell(const Run& r, double limit) {
  char buf[64];
  if (r.finished)
    std::snprintf(buf, sizeof buf, "%.3f | %.0f", r.seconds, r.peak_mb);
  else
    std::snprintf(buf, sizeof buf, "> %.0f (killed) | ≥ %.0f", limit, r.peak_mb);
  return buf;
}

std::string nfp_job(const Polygon& a, const Polygon& b, bool classify_all) {
  detail::NfpStats st;
  Nfp n = classify_all ? detail::nfp_of_set_classify_all({a}, b, &st) : detail::nfp_of_set({a}, b, &st);
  Region reg{std::move(n.closure), {}, {}};
  canonicalize(reg);  // as nfp() does
  size_t verts = 0;
  for (const Polygon& p : reg.faces) {
    verts += p.outer.size();
    for (const Ring& h : p.holes) verts += h.size();
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu | %zu / %zu | %zu / %zu / %zu / %zu | %.3f / %.3f / %.3f | %s", verts,
                n.crack_edges.size(), n.crack_points.size(), st.segments, st.pieces, st.overlap_tests, st.full_tests,
                st.t_closure, st.t_cuts, st.t_classify, digest(reg.faces, n.crack_edges, n.crack_points).c_str());
  return buf;
}
std::string cgal_job(const Polygon& a, const Polygon& b) {
  const Polygon mb = reflected(b);
  const auto s = a.holes.empty() && mb.holes.empty() ? CGAL::minkowski_sum_2(to_cgal(a.outer), to_cgal(mb.outer))
                                                     : CGAL::minkowski_sum_2(to_cgal(a), to_cgal(mb));
  return std::to_string(s.outer_boundary().size());
}
std::string ifp_job(const Polygon& sheet, const Polygon& b) {
  const Region r = ifp(sheet, b);
  return std::to_string(r.faces.size()) + " faces / " + std::to_string(r.edges.size()) + " edges / " +
         std::to_string(r.points.size()) + " points | " + digest(r.faces, r.edges, r.points);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> sizes = {"50", "100", "200", "400", "600", "1000"};
  std::vector<std::string> cases = {"star", "star_hole", "comb"};
  double limit = 60;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) sizes = bench::split_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--cases") && i + 1 < argc) cases = bench::split_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--limit") && i + 1 < argc) limit = std::stod(argv[++i]);
    else {
      std::cerr << "usage: bench_nfp_scaling [--sizes 50,100,...] [--limit SECONDS] [--cases star,star_hole,comb]\n";
      return 2;
    }
  }
  std::cout << "# bench_nfp_scaling: exact NFP (closure + cracks) vs CGAL minkowski_sum_2 closure only; one child "
               "per cell, limit "
            << limit << " s\n\n";
  std::cout << "| case | vertices | packoracle nfp s | peak MB | all pieces classified (before) s | peak MB | CGAL closure "
               "s | peak MB | nfp/CGAL | closure vertices | crack edges / points | segments / pieces / overlap tests / full "
               "direct tests | closure / cut pass / classification s | digest |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|---|\n";
  for (const std::string& c : cases)
    for (const std::string& s : sizes) {
      const int n = std::stoi(s);
      Polygon a, b;
      if (c == "comb") {
        a = comb(n);
        b = unit_square();
      } else {
        a = star(n, 40, 30, c == "star_hole");
        b = star(n, 20, 15, c == "star_hole");
      }
      const Run rn = run_child([&] { return nfp_job(a, b, false); }, limit);
      const Run ro = run_child([&] { return nfp_job(a, b, true); }, limit);
      const Run rc = run_child([&] { return cgal_job(a, b); }, limit);
      std::string ratio = rn.finished && rc.finished ? bench::fmt(rn.seconds / rc.seconds, 2) : "—";
      std::string info = rn.finished ? rn.info : "— | — | — | — | —";
      std::string info_old = ro.finished ? ro.info : "— | — | — | — | —";
      std::cout << "| " << c << " | " << n << " | " << cell(rn, limit) << " | " << cell(ro, limit) << " | "
                << cell(rc, limit) << " | " << ratio << " | " << info << " |" << std::endl;
      if (ro.finished && rn.finished && ro.info.substr(0, ro.info.find(" | ")) + ro.info.substr(ro.info.rfind(" | ")) !=
                                            rn.info.substr(0, rn.info.find(" | ")) + rn.info.substr(rn.info.rfind(" | ")))
        std::cout << "| **differs from all-pieces classification**: " << info_old << " | | | | | | | | | | | | |" << std::endl;
      if (c == "comb") {
        const Run ri = run_child([&] { return ifp_job(a, b); }, limit);
        std::cout << "| comb ifp (sheet = comb) | " << n << " | " << cell(ri, limit) << " | | | | | | "
                  << (ri.finished ? ri.info : "—") << " | | | |" << std::endl;
      }
    }
  return 0;
}
