// `diff` properties (issue #8 item 5): the exact NFP / IFP against itself is equal; a perturbed NFP
// (one vertex moved by a rational amount, down to 2^-60 and 10^-30) is found, with witnesses
// re-verified here by exact point location and Boolean areas (not by the diff code), and the
// reported areas obey area(FF) − area(FB) = area(exact) − area(candidate).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "packoracle/booleans.hpp"
#include "packoracle/diff2d.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/predicates.hpp"
#include "tests/nest2d/prop_nfp_gen.hpp"
#include "tests/test_support.hpp"

using namespace packoracle;
using namespace packoracle::test;
using namespace packoracle::diff2d;

namespace {

bool inside_any(const std::vector<Polygon>& fs, const Point2& p) {
  for (const Polygon& f : fs)
    if (locate(p, f) == Location::inside) return true;
  return false;
}

rc::Gen<Rational> gen_delta() {
  return rc::gen::exec([]() {
    const int kind = *rc::gen::inRange(0, 4);
    Rational d;
    if (kind == 0) d = frac(*rc::gen::inRange(1, 8), 4);
    else if (kind == 1) d = frac(1, 997);
    else if (kind == 2) {
      mpz_class den = 1;
      den <<= *rc::gen::inRange(20, 61);  // 2^-20 .. 2^-60
      d = Rational(mpz_class(1), den);
      d.canonicalize();
    } else d = parse_exact("1e-30");
    return *rc::gen::element(1, -1) > 0 ? d : Rational(-d);
  });
}

}  // namespace

TEST_CASE("diff: exact NFP and IFP against themselves are equal", "[property][diff]") {
  rc::prop("self-diff is empty", [] {
    const Polygon a = *gen_polygon(4), b = *gen_polygon(3);
    const Nfp n = nfp(a, b);
    const DiffResult r = diff_nfp(a, b, n, candidate_of(n), Interpretation::open);
    RC_ASSERT(r.equal);
    RC_ASSERT(r.lost_edges.empty() && r.lost_points.empty());
    const Polygon s = *gen_ortho(6, true);
    const Polygon m = *gen_ortho(2, false);
    const Region i = ifp(s, m);
    const DiffResult q = diff_ifp(s, m, i, candidate_of(i), Interpretation::closed);
    RC_ASSERT(q.equal);
    RC_ASSERT(q.lost_edges.empty() && q.lost_points.empty());
    RC_TAG(n.crack_edges.empty() && n.crack_points.empty() ? "nfp without cracks" : "nfp with cracks");
  });
}

TEST_CASE("diff: a perturbed NFP vertex is found with re-verified witnesses", "[property][diff]") {
  rc::prop("perturbation found", [] {
    const Polygon a = *gen_polygon(4), b = *gen_polygon(3);
    const Nfp n = nfp(a, b);
    RC_PRE(!n.closure.empty());
    // move one vertex of one ring of one closure polygon by (dx, dy)
    std::vector<Polygon> faces = n.closure;
    const size_t fi = *rc::gen::inRange<size_t>(0, faces.size());
    Polygon& f = faces[fi];
    const size_t ri = *rc::gen::inRange<size_t>(0, 1 + f.holes.size());
    Ring& ring = ri == 0 ? f.outer : f.holes[ri - 1];
    const size_t vi = *rc::gen::inRange<size_t>(0, ring.size());
    const Rational dx = *gen_delta();
    const Rational dy = *rc::gen::element(0, 1) ? *gen_delta() : Rational(0);
    ring[vi].x += dx;
    ring[vi].y += dy;
    Polygon moved;
    try {
      moved = make_polygon(f.outer, f.holes);
    } catch (const Error&) {
      RC_DISCARD("perturbed ring is not simple");
    }
    faces[fi] = moved;
    // the moved polygon must stay interior-disjoint from the other closure polygons
    for (size_t k = 0; k < faces.size(); ++k)
      if (k != fi) RC_PRE(intersection_area(faces[k], moved) == 0);
    Candidate c{faces, n.crack_edges, n.crack_points};
    const DiffResult r = diff_nfp(a, b, n, c, Interpretation::open);
    // the moved vertex was a real corner (collinear vertices are removed), so the sets differ
    RC_ASSERT(!r.equal);
    // areas: area(FF) − area(FB) = area(exact closure) − area(candidate), from CGAL areas
    RC_ASSERT(r.false_free.area - r.false_blocked.area == union_area(n.closure) - union_area(faces));
    if (r.false_free.witness) {
      const Point2 w = *r.false_free.witness;
      RC_ASSERT(r.false_free.evidence.has_value());
      RC_ASSERT(locate(*r.false_free.evidence, a) == Location::inside);
      RC_ASSERT(locate(*r.false_free.evidence, translated(b, w)) == Location::inside);
      RC_ASSERT(!inside_any(faces, w) || std::any_of(c.edges.begin(), c.edges.end(), [&](const Segment2& s) {
        return on_segment(w, s.a, s.b);
      }));
      RC_TAG("false-free");
    }
    if (r.false_blocked.witness) {
      const Point2 w = *r.false_blocked.witness;
      RC_ASSERT(inside_any(faces, w));
      RC_ASSERT(intersection_area(a, translated(b, w)) == 0);
      RC_TAG("false-blocked");
    }
    RC_ASSERT(r.false_free.witness.has_value() || r.false_blocked.witness.has_value());
    RC_TAG(abs(dx) < Rational(1, 1000000) ? "tiny move" : "move");
  });
}
