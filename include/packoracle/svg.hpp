// packoracle/svg.hpp — a generic SVG writer for pictures of exact inputs and results (issue #2, item 4).
// Number model: elements are given as EXACT rationals (Point2, Polygon, Region) and stored exactly;
// doubles are used only to draw: at write time every coordinate is shifted by the exact lower-left
// corner of the drawing's bounding box and only then rounded to a double, so a picture of a part at
// 1e9 with features of 1e-9 still has its features in the right place. Nothing is decided here.
//
// Drawing conventions: the world y axis points UP (the geometry group carries a transform
// `matrix(s 0 0 -s tx ty)`); polygons with holes are one <path> with fill-rule="evenodd"; stroke
// widths and marker radii are in SCREEN pixels whatever the scale; labels, the legend and the
// title are drawn in screen space so text is never mirrored. Output is deterministic (fixed
// formatting, insertion order), so equal documents give byte-identical files.
//
//   SvgDocument doc("NFP(A, B)");
//   doc.add_polygon(a, svg::Style::face("#9e9e9e"));
//   doc.add_segment(p, q, svg::Style::line("#00a000", 4), "crack");
//   doc.add_point(bl, svg::Style::marker("#d00000"), "bottom-left");
//   doc.add_legend(svg::LegendKind::line, svg::Style::line("#00a000", 4), "crack (touching only)");
//   doc.write("out.svg");   // "-" = stdout
#pragma once
#include <string>
#include <vector>

#include "packoracle/region.hpp"
#include "packoracle/shape.hpp"

namespace packoracle::svg {

struct Style {
  std::string fill = "none";      // any SVG paint: "#rrggbb", "none", ...
  double fill_opacity = 1.0;
  std::string stroke = "#000000";
  double stroke_width = 1.0;      // screen pixels
  double stroke_opacity = 1.0;
  std::string dash;               // stroke-dasharray in screen pixels, e.g. "6 3"; empty = solid
  double radius = 4.0;            // point markers: screen pixels
  bool halo = false;              // white under-stroke / ring so thin or small things stay visible

  // Presets: a filled face with a darker outline; a thick line; a round point marker with halo.
  static Style face(const std::string& colour, double opacity = 0.35);
  static Style outline(const std::string& colour, double width = 1.5, const std::string& dash = "");
  static Style line(const std::string& colour, double width = 4.0);
  static Style marker(const std::string& colour, double radius = 5.0);
};

enum class LegendKind { face, line, marker };

class SvgDocument {
 public:
  explicit SvgDocument(std::string title = "");

  // Elements are drawn in insertion order (later on top) inside the current layer.
  void begin_layer(const std::string& name);  // a new <g id="layer-NAME"> group
  void add_polygon(const Polygon& p, const Style& style, const std::string& label = "");
  void add_ring(const Ring& r, const Style& style, const std::string& label = "");  // closed outline
  void add_segment(const Point2& a, const Point2& b, const Style& style, const std::string& label = "");
  void add_point(const Point2& p, const Style& style, const std::string& label = "");
  void add_label(const Point2& at, const std::string& text, const std::string& colour = "#000000");
  // A Region: faces with `face`, isolated edges with `edge`, isolated points with `point`.
  void add_region(const Region& r, const Style& face, const Style& edge, const Style& point,
                  const std::string& label = "");
  void add_legend(LegendKind kind, const Style& style, const std::string& text);
  // Extra lines of text under the title (e.g. exact coordinates of a result).
  void add_note(const std::string& text);

  // Drawing area in pixels (the longer side of the bounding box is scaled to fit); default 800×800.
  void set_canvas(double width_px, double height_px);
  bool empty() const { return items_.empty(); }

  std::string str() const;
  void write(const std::string& path) const;  // "-" = stdout; throws Error(io_error)

 private:
  enum class Kind { path, segment, point, label };
  struct Item {
    Kind kind;
    std::vector<Ring> rings;  // path: rings; segment: one ring of 2 points; point/label: 1 point
    Style style;
    std::string text;  // label text, or <title> of a shape
    size_t layer;
  };
  struct Legend {
    LegendKind kind;
    Style style;
    std::string text;
  };
  std::string title_;
  std::vector<std::string> notes_;
  std::vector<std::string> layers_;
  std::vector<Item> items_;
  std::vector<Legend> legend_;
  double width_ = 800, height_ = 800;
};

// XML-escapes text for element content and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace packoracle::svg
