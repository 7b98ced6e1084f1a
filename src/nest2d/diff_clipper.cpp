// `diff nfp --against clipper1 --grid G` (issue #8 item 3): the candidate NFP a Clipper1-based packer
// computes (the seed's back-end), built here so a user sees the diff without writing a file.
// The only Clipper code of the library (linked by cmake/post/clipper.cmake). Number model: exact
// rationals in and out; Clipper works on the 64-bit integer grid Z²/G, and its output vertices are
// scaled back by exactly 1/G (docs/diff.md §3).
#include <polyclipping/clipper.hpp>

#include "packoracle/booleans.hpp"
#include "packoracle/diff2d.hpp"
#include "packoracle/error.hpp"

namespace packoracle::diff2d {

namespace {

// |x·G| must stay inside Clipper's exact range (hiRange ≈ 4.6·10^18) also for the sum of two.
const mpz_class kMaxScaled("1000000000000000000");

// Nearest integer to v, ties away from zero (Clipper's own Round(double)).
ClipperLib::cInt round_to_grid(const Rational& v) {
  const Rational a = abs(v) + Rational(1, 2);
  mpz_class n = a.get_num() / a.get_den();  // floor of a positive value
  if (n > kMaxScaled)
    throw Error(ErrorCode::invalid_argument,
                "--grid: a scaled coordinate exceeds 10^18 (Clipper1's integer range); use a smaller grid");
  if (v < 0) n = -n;
  return static_cast<ClipperLib::cInt>(n.get_si());
}

ClipperLib::Path to_path(const Ring& r, const Rational& g) {
  ClipperLib::Path out;
  for (const Point2& p : r) out.push_back(ClipperLib::IntPoint(round_to_grid(p.x * g), round_to_grid(p.y * g)));
  return out;
}

Ring from_path(const ClipperLib::Path& p, const Rational& g) {
  Ring r;
  for (const ClipperLib::IntPoint& q : p) {
    Point2 v{Rational(mpz_class(static_cast<long>(q.X))) / g, Rational(mpz_class(static_cast<long>(q.Y))) / g};
    v.x.canonicalize();
    v.y.canonicalize();
    r.push_back(v);
  }
  return r;
}

// Outer nodes of the tree: each gives outer \ holes; nested islands are outer nodes again.
void collect(const ClipperLib::PolyNode& node, const Rational& g, std::vector<Polygon>& faces) {
  for (const ClipperLib::PolyNode* child : node.Childs) {
    if (child->IsHole()) {
      collect(*child, g, faces);
      continue;
    }
    if (child->Contour.size() < 3) continue;
    const Polygon outer = make_polygon(from_path(child->Contour, g), {});
    std::vector<Polygon> holes;
    for (const ClipperLib::PolyNode* h : child->Childs)
      if (h->Contour.size() >= 3) holes.push_back(make_polygon(from_path(h->Contour, g), {}));
    for (Polygon& f : difference({outer}, holes)) faces.push_back(std::move(f));
    collect(*child, g, faces);
  }
}

}  // namespace

Candidate clipper1_nfp(const Polygon& fixed, const Polygon& moving, const Rational& grid) {
  if (grid <= 0) throw Error(ErrorCode::invalid_argument, "--grid must be > 0");
  const Polygon mb = reflected(moving);
  ClipperLib::Paths a;
  a.push_back(to_path(fixed.outer, grid));
  for (const Ring& h : fixed.holes) a.push_back(to_path(h, grid));
  const ClipperLib::Path pattern = to_path(mb.outer, grid);  // Clipper's pattern is one path: B's holes are ignored
  ClipperLib::Paths sum;
  ClipperLib::MinkowskiSum(pattern, a, sum, true);
  // the sweep leaves the interior open: fill it with A + (−B)_0 and (−B) + A_0 (non-zero rule)
  ClipperLib::Paths fill_a = a;
  for (ClipperLib::Path& p : fill_a)
    for (ClipperLib::IntPoint& q : p) {
      q.X += pattern[0].X;
      q.Y += pattern[0].Y;
    }
  ClipperLib::Path fill_b = pattern;
  for (ClipperLib::IntPoint& q : fill_b) {
    q.X += a[0][0].X;
    q.Y += a[0][0].Y;
  }
  ClipperLib::Clipper c;
  c.StrictlySimple(true);
  c.AddPaths(sum, ClipperLib::ptSubject, true);
  c.AddPaths(fill_a, ClipperLib::ptClip, true);
  c.AddPath(fill_b, ClipperLib::ptClip, true);
  ClipperLib::PolyTree tree;
  if (!c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero))
    throw Error(ErrorCode::internal, "Clipper1 union failed");
  std::vector<Polygon> faces;
  collect(tree, grid, faces);
  Candidate out;
  out.faces = union_of(faces);
  return out;
}

}  // namespace packoracle::diff2d
