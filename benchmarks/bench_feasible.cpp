// bench_feasible — feasible-set time per bottom-left step (issue #2, "Benchmarks"): a small greedy
// bottom-left loop on ESICUP instances (0° only, the first N parts in item order with demands
// expanded) on a rectangular sheet [0, W] × [0, strip_height]; at each step the moving part is
// placed at the exact bottom-left point of F (§1.5) or skipped when F = ∅. Per step, measured in
// the same run on the same problem:
//   * packoracle::feasible_set            exact closed F (regularized fast path + exact recovery of
//                                         the lower-dimensional parts, §1.4);
//   * detail::feasible_set_regularized    the regularized-Boolean peer fast packers use (IFP faces
//                                         minus ∪ NFP closures, lower-dimensional parts dropped);
//   * packoracle::feasible_set_reference  the slow independent exact reference (full arrangement +
//                                         direct tests), run while its time budget lasts, in a child
//                                         process (a crash is counted, not fatal); its region must
//                                         equal the fast one exactly as a point set (straight-through
//                                         ring vertices dropped, canonical order), counted.
// "BL changed" counts the steps where the lower-dimensional parts of F move the bottom-left point:
// the regularized peer's bottom-left differs from the exact one (or it finds F empty).
//
// Usage: bench_feasible [--instances a,b,...] [--parts N] [--reference-budget SECONDS]
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <iostream>
#include <map>

#include "benchmarks/esicup.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "src/nest2d/feasible_internal.hpp"

using namespace packoracle;

namespace {
std::string pt(const std::optional<Point2>& p) {
  return p ? "(" + to_string(p->x) + ", " + to_string(p->y) + ")" : "none";
}
// Compare point SETS, not representations: a face ring may carry straight-through (collinear)
// vertices in one path and not in the other. Drop them, then put the region in canonical order.
void drop_straight_vertices(Ring& r) {
  for (bool changed = true; changed && r.size() > 3;) {
    changed = false;
    for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
      const Point2& a = r[(i + r.size() - 1) % r.size()];
      const Point2& c = r[(i + 1) % r.size()];
      if (orientation(a, r[i], c) == 0) {
        r.erase(r.begin() + static_cast<long>(i));
        changed = true;
        break;
      }
    }
  }
}
std::string set_key(Region r) {
  for (Polygon& f : r.faces) {
    drop_straight_vertices(f.outer);
    for (Ring& h : f.holes) drop_straight_vertices(h);
  }
  canonicalize(r);
  return to_json(r).dump();
}
std::string summary(const FeasibleResult& r) {
  Rational a = 0;
  for (const Polygon& f : r.feasible.faces) a += area(f);
  return std::to_string(r.feasible.faces.size()) + " faces (area " + to_string(a) + "), " +
         std::to_string(r.feasible.edges.size()) + " edges, " + std::to_string(r.feasible.points.size()) +
         " points, BL " + pt(r.bottom_left) + " dim " + std::to_string(r.dimension);
}

// The reference runs in a child process, so that a crash in it (seen: a CGAL point-location
// stack overflow) is reported as such instead of killing the benchmark. The child sends back its
// time and its result as text: "ms\n" + canonical JSON of the region + "\n" + BL + "\n" + dim.
struct ReferenceRun {
  bool ok = false;
  std::string failure;
  double ms = 0;
  std::string region_json, bl;
  int dimension = -1;
};
ReferenceRun run_reference(const FeasibleProblem& pb) {
  ReferenceRun out;
  int fd[2];
  if (pipe(fd) != 0) {
    out.failure = "pipe failed";
    return out;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    std::string msg;
    try {
      const auto t0 = bench::Clock::now();
      FeasibleResult r = feasible_set_reference(pb);
      const double ms = bench::ms_since(t0);
      msg = "ok\n" + std::to_string(ms) + "\n" + set_key(r.feasible) + "\n" + pt(r.bottom_left) + "\n" +
            std::to_string(r.dimension) + "\n";
    } catch (const std::exception& e) {
      msg = std::string("error\n") + e.what() + "\n";
    }
    size_t done = 0;
    while (done < msg.size()) {
      const ssize_t w = write(fd[1], msg.data() + done, msg.size() - done);
      if (w <= 0) break;
      done += static_cast<size_t>(w);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[65536];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) {
    out.failure = WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")" : "died";
    return out;
  }
  std::istringstream in(text);
  std::string tag, line;
  std::getline(in, tag);
  if (tag != "ok") {
    std::getline(in, line);
    out.failure = "threw: " + line;
    return out;
  }
  std::getline(in, line);
  out.ms = std::stod(line);
  std::getline(in, out.region_json);
  std::getline(in, out.bl);
  std::getline(in, line);
  out.dimension = std::stoi(line);
  out.ok = true;
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names = {"shapes0", "jakobs1", "fu", "marques"};
  size_t parts = 20;
  double reference_budget_s = 20;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--instances") && i + 1 < argc) names = bench::split_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--parts") && i + 1 < argc) parts = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--reference-budget") && i + 1 < argc) reference_budget_s = std::stod(argv[++i]);
    else {
      std::cerr << "usage: bench_feasible [--instances a,b,...] [--parts N] [--reference-budget SECONDS]\n";
      return 2;
    }
  }
  const std::string dir = bench::data_root() + "/esicup/instances/spp/";
  std::cout << "# bench_feasible: greedy bottom-left loop, first " << parts << " parts at 0°, sheet [0, W] x [0, strip_height]\n";
  std::cout << "# W = ceil(1.2 * total part area / strip_height + widest part); reference budget " << reference_budget_s
            << " s per instance\n\n";
  std::cout << "| instance | W | steps | placed | exact feasible_set median / mean ms | regularized median / mean ms | "
               "exact/regularized (median) | reference median / mean ms (steps) | exact = reference | BL changed by "
               "lower-dim parts | BL dimension 0 / 1 / 2 |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bool failed = false;
  for (const std::string& name : names) {
    bench::Instance inst;
    try {
      inst = bench::load_instance(dir + name + ".json");
    } catch (const std::exception& e) {
      std::cout << "| " << name << " | skipped: " << e.what() << " |\n";
      continue;
    }
    std::vector<Polygon> seq;
    for (const auto& it : inst.items)
      for (long d = 0; d < it.demand && seq.size() < parts; ++d) seq.push_back(it.shape);
    Rational total_area = 0, widest = 0;
    for (const Polygon& p : seq) {
      total_area += area(p);
      const Box2 b = bounding_box(p);
      if (b.max.x - b.min.x > widest) widest = b.max.x - b.min.x;
    }
    const Rational wq = Rational(6, 5) * total_area / inst.strip_height + widest;
    const mpz_class w = (wq.get_num() + wq.get_den() - 1) / wq.get_den();
    const Rational W(w), H = inst.strip_height;
    FeasibleProblem pb;
    pb.sheet = make_polygon({{0, 0}, {W, 0}, {W, H}, {0, H}}, {});
    bench::Stats fast, reg, ref;
    size_t placed = 0, bl_changed = 0, ref_equal = 0, ref_steps = 0, ref_failed = 0;
    std::map<int, size_t> dims;
    double ref_spent = 0;
    for (size_t k = 0; k < seq.size(); ++k) {
      pb.moving = seq[k];
      auto t0 = bench::Clock::now();
      FeasibleResult exact;
      try {
        exact = feasible_set(pb);
      } catch (const std::exception& e) {
        std::cerr << name << " step " << k << ": feasible_set failed: " << e.what() << "\n";
        failed = true;
        break;
      }
      fast.add(bench::ms_since(t0));
      t0 = bench::Clock::now();
      const FeasibleResult regular = detail::feasible_set_regularized(pb);
      reg.add(bench::ms_since(t0));
      if (regular.bottom_left != exact.bottom_left) {
        ++bl_changed;
        std::cerr << name << " step " << k << ": exact BL " << pt(exact.bottom_left) << " (dim " << exact.dimension
                  << "), regularized BL " << pt(regular.bottom_left) << "\n";
      }
      if (ref_spent < reference_budget_s * 1000) {
        const ReferenceRun r = run_reference(pb);
        ++ref_steps;
        if (!r.ok) {
          ++ref_failed;
          std::cerr << name << " step " << k << ": feasible_set_reference " << r.failure << "\n";
        } else {
          ref.add(r.ms);
          ref_spent += r.ms;
          const Region& fe = exact.feasible;
          if (r.region_json == set_key(fe) && r.bl == pt(exact.bottom_left) && r.dimension == exact.dimension)
            ++ref_equal;
          else
            std::cerr << name << " step " << k << ": fast and reference feasible sets DIFFER: fast " << summary(exact)
                      << "; reference BL " << r.bl << " dim " << r.dimension << "\n";
          if (std::getenv("BENCH_DUMP")) {  // both regions, for a diff by hand
            const std::string base = "/tmp/bench_feasible_" + name + "_" + std::to_string(k);
            write_text_file(base + "_fast.json", set_key(fe) + "\n");
            write_text_file(base + "_reference.json", r.region_json + "\n");
          }
        }
      }
      if (exact.bottom_left) {
        ++placed;
        ++dims[exact.dimension];
        pb.obstacles.push_back(translated(pb.moving, *exact.bottom_left));
      }
    }
    if (ref_equal != ref_steps) failed = true;
    std::cout << "| " << inst.name << " | " << to_string(W) << " | " << fast.v.size() << " | " << placed << " | "
              << bench::fmt(fast.median()) << " / " << bench::fmt(fast.mean()) << " | " << bench::fmt(reg.median())
              << " / " << bench::fmt(reg.mean()) << " | " << bench::fmt(fast.median() / reg.median(), 2) << " | "
              << bench::fmt(ref.median()) << " / " << bench::fmt(ref.mean()) << " (" << ref_steps << ") | " << ref_equal
              << "/" << ref_steps << (ref_failed ? " (" + std::to_string(ref_failed) + " failed)" : std::string()) << " | " << bl_changed << "/" << fast.v.size() << " | " << dims[0] << " / " << dims[1]
              << " / " << dims[2] << " |" << std::endl;
  }
  return failed ? 1 : 0;
}
