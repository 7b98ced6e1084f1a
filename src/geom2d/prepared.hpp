// A polygon prepared for repeated exact direct tests (issue #12 goal 1): the images of its vertices
// (docs/filtered_kernel.md), outward-rounded edge and vertex boxes sorted by their left end, and its
// exact bounding box, computed once. Private to the 2D translation units.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "src/core/filtered_kernel.hpp"
#include "src/geom2d/internal.hpp"

namespace packoracle::detail {

struct PreparedPolygon {
  const Polygon* poly = nullptr;       // must outlive this
  std::vector<Edge> edges;             // edges_of(*poly): outer then holes
  std::vector<std::uint32_t> ring_end; // edges [ring_end[r−1], ring_end[r]) form ring r (outer first)
  std::vector<fk::FPoint> fa, fb;      // images of edges[i].a and edges[i].b
  std::vector<fk::FBox> ebox, vbox;    // boxes of edge i and of its start vertex edges[i].a
  std::vector<std::uint32_t> ex, vx;   // edge / vertex indices ascending by box x0
  fk::FBox box{};                      // outward box of the whole polygon
  Box2 exact_box;                      // bounding_box(*poly)
};

PreparedPolygon prepare(const Polygon& p);

// = interiors_overlap(*a.poly, *b.poly), the same witness (the same search order), with box
// culling and cached images. With witness = false the answer is the same but the point returned is
// only the crossing or boundary point that proves the overlap (not inside both; no witness search).
std::optional<Point2> interiors_overlap(const PreparedPolygon& a, const PreparedPolygon& b, bool witness = true);

// = contains(*a.poly, *b.poly): B ⊆ A as closed sets.
bool contains(const PreparedPolygon& a, const PreparedPolygon& b);

// locate(p, *q.poly) with the image fp of p (every sign exact; filters on the cached images).
Location locate(const Point2& p, const fk::FPoint& fp, const PreparedPolygon& q);

// Every (i, j) with A[i] and B[j] meeting (closed boxes), ascending; ax / bx sort A / B by x0.
std::vector<std::pair<std::uint32_t, std::uint32_t>> box_pairs(const std::vector<fk::FBox>& A,
                                                               const std::vector<std::uint32_t>& ax,
                                                               const std::vector<fk::FBox>& B,
                                                               const std::vector<std::uint32_t>& bx);

}  // namespace packoracle::detail
