// Consumer of the installed packoracle (issue #9): nfp and certify on tiny inputs whose answers are
// derived by hand below, and the JSON writers. Exit 0 = all checks hold.
#include <iostream>
#include <string>

#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"
#include "packoracle/geometry2d_json.hpp"
#include "packoracle/nest2d.hpp"

using namespace packoracle;

static int failures = 0;
static void check(bool ok, const std::string& what) {
  std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
  failures += !ok;
}

static Polygon rect(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1) {
  return make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {});
}

int main() {
  // NFP(A, B) = A ⊕ (−B). A = [0,2]×[0,1], B = [0,1]²: −B = [−1,0]², so the closure is
  // [−1,2]×[−1,1] (area 3·2 = 6), one face, no cracks. B+p overlaps A iff p is interior:
  // p = (1/2, 0) overlaps, p = (2, 0) only touches (B's left edge on A's right edge).
  const Polygon a = rect(0, 0, 2, 1), b = rect(0, 0, 1, 1);
  const Nfp n = nfp(a, b);
  check(n.closure.size() == 1, "nfp: one closure face");
  check(n.closure.size() == 1 && area(n.closure[0]) == 6, "nfp: closure area 6");
  check(n.closure.size() == 1 && bounding_box(n.closure[0]).min == Point2{-1, -1} &&
            bounding_box(n.closure[0]).max == Point2{2, 1},
        "nfp: closure bbox [-1,2]x[-1,1]");
  check(n.crack_edges.empty() && n.crack_points.empty(), "nfp: no cracks");
  check(in_overlap_locus(n, Point2{Rational(1, 2), 0}), "nfp: p = (1/2, 0) overlaps");
  check(!in_overlap_locus(n, Point2{2, 0}), "nfp: p = (2, 0) only touches");
  const std::string doc = dump(nfp_document(n));
  check(doc.find("\"closure\"") != std::string::npos && doc.find("\"-1\"") != std::string::npos,
        "nfp: JSON document written");

  // certify: sheet [0,2]×[0,1], item = unit square, demand 2.
  // (a) at x = 0 and x = 1: the squares share an edge: touching, not overlapping -> feasible,
  //     utilization = 2/2 = 1. (b) at x = 0 and x = 1/2: overlap [1/2,1]×[0,1], area 1/2 -> infeasible.
  certify::Layout layout;
  layout.name = "consumer";
  layout.format = "packoracle";
  layout.kind = certify::LayoutKind::sheet;
  certify::ItemType item;
  item.id = "square";
  item.shape = b;
  item.demand = 2;
  layout.items.push_back(item);
  certify::Container sheet;
  sheet.id = "sheet";
  sheet.shape = a;
  sheet.is_rectangle = true;
  layout.containers.push_back(sheet);
  certify::Placement p0, p1;
  p0.item = p1.item = 0;
  p0.translation = {0, 0};
  p1.translation = {1, 0};
  layout.placements = {p0, p1};
  const certify::Report ok = certify::certify(layout, certify::Options{});
  check(ok.verdict == certify::Verdict::feasible, "certify: edge-sharing squares are feasible");
  check(ok.overlapping_pairs == 0 && ok.touching_pairs == 1, "certify: 0 overlapping, 1 touching pair");
  check(ok.metrics.utilization == 1, "certify: utilization 1");

  layout.placements[1].translation = {Rational(1, 2), 0};
  const certify::Report bad = certify::certify(layout, certify::Options{});
  check(bad.verdict == certify::Verdict::infeasible, "certify: overlapping squares are infeasible");
  check(bad.overlapping_pairs == 1, "certify: 1 overlapping pair");
  const Rational* max_overlap = std::get_if<Rational>(&bad.metrics.max_overlap_area);
  check(max_overlap && *max_overlap == Rational(1, 2), "certify: overlap area 1/2");
  check(dump(certify::to_json(bad)).find("\"infeasible\"") != std::string::npos, "certify: JSON report written");

  std::cout << (failures ? "consumer: FAILED\n" : "consumer: all checks passed\n");
  return failures ? 1 : 0;
}
