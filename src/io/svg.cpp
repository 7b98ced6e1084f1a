// SVG writer (include/packoracle/svg.hpp; issue #2, item 4). Exact elements, doubles only to draw.
#include "packoracle/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::svg {

Style Style::face(const std::string& colour, double opacity) {
  Style s;
  s.fill = colour;
  s.fill_opacity = opacity;
  s.stroke = colour;
  s.stroke_width = 1.5;
  return s;
}
Style Style::outline(const std::string& colour, double width, const std::string& dash) {
  Style s;
  s.stroke = colour;
  s.stroke_width = width;
  s.dash = dash;
  return s;
}
Style Style::line(const std::string& colour, double width) {
  Style s;
  s.stroke = colour;
  s.stroke_width = width;
  s.halo = true;
  return s;
}
Style Style::marker(const std::string& colour, double radius) {
  Style s;
  s.fill = colour;
  s.stroke = "#ffffff";
  s.stroke_width = 1.5;
  s.radius = radius;
  s.halo = true;
  return s;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// Fixed formatting so output is byte-identical across runs; never "-0", "nan" or "inf".
std::string num(double v) {
  if (!std::isfinite(v)) v = 0;
  if (v == 0) v = 0;  // drops the sign of -0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string short_exact(const Rational& x) {
  std::string s = to_string(x);
  if (s.size() > 40) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "~%.12g", to_double(x));
    return buf;
  }
  return s;
}

std::string point_text(const Point2& p) { return "(" + short_exact(p.x) + ", " + short_exact(p.y) + ")"; }

}  // namespace

SvgDocument::SvgDocument(std::string title) : title_(std::move(title)) { layers_.push_back("main"); }

void SvgDocument::begin_layer(const std::string& name) { layers_.push_back(name); }

void SvgDocument::add_polygon(const Polygon& p, const Style& style, const std::string& label) {
  Item it{Kind::path, {}, style, label, layers_.size() - 1};
  it.rings.push_back(p.outer);
  for (const Ring& h : p.holes) it.rings.push_back(h);
  items_.push_back(std::move(it));
  if (!label.empty()) {
    const Box2 b = bounding_box(p);
    add_label({(b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2}, label, "#000000");
  }
}

void SvgDocument::add_ring(const Ring& r, const Style& style, const std::string& label) {
  Style s = style;
  Item it{Kind::path, {r}, s, label, layers_.size() - 1};
  items_.push_back(std::move(it));
}

void SvgDocument::add_segment(const Point2& a, const Point2& b, const Style& style, const std::string& label) {
  items_.push_back(Item{Kind::segment, {Ring{a, b}}, style,
                        (label.empty() ? std::string("segment") : label) + " " + point_text(a) + "–" + point_text(b),
                        layers_.size() - 1});
  if (!label.empty()) add_label({(a.x + b.x) / 2, (a.y + b.y) / 2}, label, style.stroke);
}

void SvgDocument::add_point(const Point2& p, const Style& style, const std::string& label) {
  items_.push_back(Item{Kind::point, {Ring{p}}, style,
                        (label.empty() ? std::string("point") : label) + " " + point_text(p), layers_.size() - 1});
  if (!label.empty()) add_label(p, label, style.fill == "none" ? style.stroke : style.fill);
}

void SvgDocument::add_label(const Point2& at, const std::string& text, const std::string& colour) {
  Style s;
  s.fill = colour;
  items_.push_back(Item{Kind::label, {Ring{at}}, s, text, layers_.size() - 1});
}

void SvgDocument::add_region(const Region& r, const Style& face, const Style& edge, const Style& point,
                             const std::string& label) {
  for (const Polygon& f : r.faces) add_polygon(f, face);
  for (const Segment2& s : r.edges) add_segment(s.a, s.b, edge);
  for (const Point2& p : r.points) add_point(p, point);
  if (!label.empty() && !r.empty()) {
    // label the region once, at its first element
    if (!r.faces.empty()) add_label(r.faces.front().outer.front(), label, face.stroke);
    else if (!r.edges.empty()) add_label(r.edges.front().a, label, edge.stroke);
    else add_label(r.points.front(), label, point.fill);
  }
}

void SvgDocument::add_legend(LegendKind kind, const Style& style, const std::string& text) {
  legend_.push_back(Legend{kind, style, text});
}

void SvgDocument::add_note(const std::string& text) { notes_.push_back(text); }

void SvgDocument::set_canvas(double width_px, double height_px) {
  width_ = std::max(100.0, width_px);
  height_ = std::max(100.0, height_px);
}

std::string SvgDocument::str() const {
  // Exact bounding box of everything drawn.
  bool any = false;
  Point2 lo{0, 0}, hi{0, 0};
  for (const Item& it : items_)
    for (const Ring& r : it.rings)
      for (const Point2& p : r) {
        if (!any) {
          lo = hi = p;
          any = true;
          continue;
        }
        if (p.x < lo.x) lo.x = p.x;
        if (p.y < lo.y) lo.y = p.y;
        if (p.x > hi.x) hi.x = p.x;
        if (p.y > hi.y) hi.y = p.y;
      }
  double dx = to_double(hi.x - lo.x), dy = to_double(hi.y - lo.y);
  // Degenerate boxes (a point, a segment): give the empty direction the other's extent (or 1).
  double pad_x = 0, pad_y = 0;  // world units added on both sides to centre a degenerate box
  if (!(dx > 0) && !(dy > 0)) { dx = dy = 1; pad_x = pad_y = 0.5; }
  if (!(dx > 0)) { pad_x = dy / 2; dx = dy; }
  if (!(dy > 0)) { pad_y = dx / 2; dy = dx; }
  const double s = std::min(width_ / dx, height_ / dy);
  const double draw_w = dx * s, draw_h = dy * s;
  const double margin = 36;
  const double header = 14 + (title_.empty() ? 0 : 22) + 16.0 * notes_.size();
  size_t longest = 6;  // legend width from its longest text (~7.5 px per character at 13 px)
  for (const Legend& l : legend_) longest = std::max(longest, l.text.size());
  const double legend_w = legend_.empty() ? 0 : 76 + 7.5 * static_cast<double>(longest);
  const double inner = 14;  // pixels between the frame and the drawing, so border markers stay visible
  const double footer = 28;
  const double W = margin + draw_w + 2 * inner + margin + legend_w;
  const double legend_h = legend_.empty() ? 0 : 40 + 24.0 * legend_.size();
  const double H = header + margin + std::max(draw_h + 2 * inner, legend_h) + footer;
  const double ox = margin + inner, oy = header + margin + inner;  // screen position of the box's top-left
  // world (relative to lo, plus padding) -> screen
  auto U = [&](const Point2& p) { return to_double(p.x - lo.x) + pad_x; };
  auto V = [&](const Point2& p) { return to_double(p.y - lo.y) + pad_y; };
  auto SX = [&](const Point2& p) { return ox + s * U(p); };
  auto SY = [&](const Point2& p) { return oy + draw_h - s * V(p); };
  auto user = [&](double px) { return px / s; };  // screen pixels -> user units

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(W) << "\" height=\"" << num(H)
    << "\" viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n";
  if (!title_.empty()) o << "<title>" << xml_escape(title_) << "</title>\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  // frame of the drawing area
  o << "<rect x=\"" << num(ox - inner) << "\" y=\"" << num(oy - inner) << "\" width=\"" << num(draw_w + 2 * inner)
    << "\" height=\"" << num(draw_h + 2 * inner) << "\" fill=\"#fafafa\" stroke=\"#dddddd\" stroke-width=\"1\"/>\n";
  double ty = 24;
  if (!title_.empty()) {
    o << "<text x=\"" << num(margin) << "\" y=\"" << num(ty)
      << "\" font-family=\"sans-serif\" font-size=\"16\" font-weight=\"bold\" fill=\"#000000\">" << xml_escape(title_)
      << "</text>\n";
    ty += 20;
  }
  for (const std::string& n : notes_) {
    o << "<text x=\"" << num(margin) << "\" y=\"" << num(ty)
      << "\" font-family=\"monospace\" font-size=\"12\" fill=\"#333333\">" << xml_escape(n) << "</text>\n";
    ty += 16;
  }

  auto style_attrs = [&](const Style& st, bool filled) {
    std::ostringstream a;
    a << " fill=\"" << (filled ? xml_escape(st.fill) : std::string("none")) << "\"";
    if (filled && st.fill != "none" && st.fill_opacity != 1) a << " fill-opacity=\"" << num(st.fill_opacity) << "\"";
    a << " stroke=\"" << xml_escape(st.stroke) << "\"";
    if (st.stroke != "none") {
      a << " stroke-width=\"" << num(user(st.stroke_width)) << "\"";
      if (st.stroke_opacity != 1) a << " stroke-opacity=\"" << num(st.stroke_opacity) << "\"";
      if (!st.dash.empty()) {
        std::istringstream ds(st.dash);
        std::string out;
        double v;
        while (ds >> v) out += (out.empty() ? "" : " ") + num(user(v));
        if (!out.empty()) a << " stroke-dasharray=\"" << out << "\"";
      }
      a << " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    }
    return a.str();
  };

  // Geometry, y up: user (u, v) -> screen (ox + s u, oy + draw_h − s v).
  o << "<g id=\"geometry\" transform=\"matrix(" << num(s) << " 0 0 " << num(-s) << " " << num(ox) << " "
    << num(oy + draw_h) << ")\">\n";
  for (size_t layer = 0; layer < layers_.size(); ++layer) {
    bool open = false;
    for (const Item& it : items_) {
      if (it.layer != layer || it.kind == Kind::label) continue;
      if (!open) {
        o << "<g id=\"layer-" << xml_escape(layers_[layer]) << "\">\n";
        open = true;
      }
      const std::string title = it.text.empty() ? "" : "<title>" + xml_escape(it.text) + "</title>";
      if (it.kind == Kind::path) {
        std::ostringstream d;
        for (const Ring& r : it.rings) {
          for (size_t i = 0; i < r.size(); ++i) d << (i == 0 ? "M" : " L") << num(U(r[i])) << " " << num(V(r[i]));
          d << " Z ";
        }
        std::string ds = d.str();
        if (!ds.empty()) ds.pop_back();
        if (it.style.halo)
          o << "<path d=\"" << ds << "\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\""
            << num(user(it.style.stroke_width + 4)) << "\" stroke-linejoin=\"round\"/>\n";
        o << "<path d=\"" << ds << "\" fill-rule=\"evenodd\"" << style_attrs(it.style, true) << ">" << title
          << "</path>\n";
      } else if (it.kind == Kind::segment) {
        const Point2 &a = it.rings[0][0], &b = it.rings[0][1];
        const std::string xy = " x1=\"" + num(U(a)) + "\" y1=\"" + num(V(a)) + "\" x2=\"" + num(U(b)) + "\" y2=\"" +
                               num(V(b)) + "\"";
        if (it.style.halo)
          o << "<line" << xy << " stroke=\"#ffffff\" stroke-width=\"" << num(user(it.style.stroke_width + 4))
            << "\" stroke-linecap=\"round\"/>\n";
        o << "<line" << xy << style_attrs(it.style, false) << ">" << title << "</line>\n";
      } else if (it.kind == Kind::point) {
        const Point2& p = it.rings[0][0];
        const std::string c = " cx=\"" + num(U(p)) + "\" cy=\"" + num(V(p)) + "\"";
        if (it.style.halo)
          o << "<circle" << c << " r=\"" << num(user(it.style.radius + 3)) << "\" fill=\"#ffffff\" fill-opacity=\"0.85\""
            << " stroke=\"" << xml_escape(it.style.fill == "none" ? it.style.stroke : it.style.fill)
            << "\" stroke-width=\"" << num(user(1)) << "\"/>\n";
        o << "<circle" << c << " r=\"" << num(user(it.style.radius)) << "\"" << style_attrs(it.style, true) << ">"
          << title << "</circle>\n";
      }
    }
    if (open) o << "</g>\n";
  }
  o << "</g>\n";

  // Labels in screen space (never mirrored), white halo drawn first.
  bool labels = false;
  for (const Item& it : items_) {
    if (it.kind != Kind::label) continue;
    if (!labels) {
      o << "<g id=\"labels\" font-family=\"sans-serif\" font-size=\"12\">\n";
      labels = true;
    }
    const Point2& p = it.rings[0][0];
    const std::string xy = " x=\"" + num(SX(p) + 7) + "\" y=\"" + num(SY(p) - 7) + "\"";
    o << "<text" << xy << " fill=\"#ffffff\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\">"
      << xml_escape(it.text) << "</text>\n";
    o << "<text" << xy << " fill=\"" << xml_escape(it.style.fill) << "\">" << xml_escape(it.text) << "</text>\n";
  }
  if (labels) o << "</g>\n";

  // Legend column.
  if (!legend_.empty()) {
    const double lx = ox + draw_w + inner + margin;
    double ly = oy - inner;
    o << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"13\">\n";
    o << "<rect x=\"" << num(lx - 8) << "\" y=\"" << num(ly - 8) << "\" width=\"" << num(legend_w - 16)
      << "\" height=\"" << num(legend_h) << "\" fill=\"#ffffff\" stroke=\"#bbbbbb\"/>\n";
    o << "<text x=\"" << num(lx) << "\" y=\"" << num(ly + 12) << "\" font-weight=\"bold\">Legend</text>\n";
    ly += 32;
    for (const Legend& l : legend_) {
      const Style& st = l.style;
      if (l.kind == LegendKind::face) {
        o << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 7) << "\" width=\"30\" height=\"14\" fill=\""
          << xml_escape(st.fill) << "\" fill-opacity=\"" << num(st.fill == "none" ? 1 : st.fill_opacity) << "\" stroke=\""
          << xml_escape(st.stroke) << "\" stroke-width=\"" << num(std::min(st.stroke_width, 3.0)) << "\""
          << (st.dash.empty() ? "" : " stroke-dasharray=\"" + xml_escape(st.dash) + "\"") << "/>\n";
      } else if (l.kind == LegendKind::line) {
        o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 30) << "\" y2=\"" << num(ly)
          << "\" stroke=\"" << xml_escape(st.stroke) << "\" stroke-width=\"" << num(st.stroke_width)
          << "\" stroke-linecap=\"round\"/>\n";
      } else {
        if (st.halo)
          o << "<circle cx=\"" << num(lx + 15) << "\" cy=\"" << num(ly) << "\" r=\"" << num(st.radius + 3)
            << "\" fill=\"#ffffff\" stroke=\"" << xml_escape(st.fill == "none" ? st.stroke : st.fill)
            << "\" stroke-width=\"1\"/>\n";
        o << "<circle cx=\"" << num(lx + 15) << "\" cy=\"" << num(ly) << "\" r=\"" << num(st.radius) << "\" fill=\""
          << xml_escape(st.fill) << "\" stroke=\"" << xml_escape(st.stroke) << "\" stroke-width=\""
          << num(st.stroke_width) << "\"/>\n";
      }
      o << "<text x=\"" << num(lx + 40) << "\" y=\"" << num(ly + 4.5) << "\" fill=\"#000000\">" << xml_escape(l.text)
        << "</text>\n";
      ly += 24;
    }
    o << "</g>\n";
  }

  // Footer: the extent in world units (y up).
  std::string extent = any ? "x: " + short_exact(lo.x) + " … " + short_exact(hi.x) + "    y: " + short_exact(lo.y) +
                                 " … " + short_exact(hi.y) + "    (y axis up)"
                           : "(nothing drawn)";
  o << "<text x=\"" << num(margin) << "\" y=\"" << num(H - 10)
    << "\" font-family=\"monospace\" font-size=\"11\" fill=\"#555555\">" << xml_escape(extent) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

void SvgDocument::write(const std::string& path) const { write_text_file(path, str()); }

}  // namespace packoracle::svg
