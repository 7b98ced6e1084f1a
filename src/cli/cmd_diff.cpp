// `packoracle diff nfp | ifp` (issue #8): a fast packer's NFP / IFP against the exact one
// (docs/diff.md). Exit 0 when equal, 1 when not.
//
// Error items: `diff nfp` FIXED 0, MOVING 1, candidate polygons 2, 3, ...; `diff ifp` SHEET -1,
// MOVING 0, candidate polygons 1, 2, ...
#include <algorithm>
#include <cctype>
#include <memory>

#include "packoracle/esicup_xml.hpp"
#include "packoracle/nest_json.hpp"

#include "packoracle/diff2d.hpp"
#include "packoracle/diff_json.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/arrangement.hpp"
#include "packoracle/booleans.hpp"
#include "packoracle/certify2d.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/nest2d.hpp"
#include "packoracle/svg.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

using diff2d::Candidate;

Segment2 read_segment(const Json& v, NumberModel model, const std::string& where) {
  if (!v.is_array() || v.size() != 2) throw Error(ErrorCode::wrong_type, where + " must be [[x, y], [x, y]]");
  return {read_point(v[0], model, where + "[0]"), read_point(v[1], model, where + "[1]")};
}

void read_region_into(const Json& v, NumberModel model, long first_item, const std::string& where, Candidate& c,
                      const char* edges_key, const char* points_key, const Json* lower) {
  const Json& faces = v;
  if (!faces.is_array()) throw Error(ErrorCode::wrong_type, where + " must be an array of shapes");
  for (size_t i = 0; i < faces.size(); ++i)
    c.faces.push_back(read_shape(faces[i], model, first_item + static_cast<long>(i), where + "[" + std::to_string(i) + "]"));
  if (!lower) return;
  if (lower->contains(edges_key)) {
    const Json& e = lower->at(edges_key);
    if (!e.is_array()) throw Error(ErrorCode::wrong_type, where + ": " + edges_key + " must be an array");
    for (size_t i = 0; i < e.size(); ++i) c.edges.push_back(read_segment(e[i], model, std::string(edges_key) + "[" + std::to_string(i) + "]"));
  }
  if (lower->contains(points_key)) {
    const Json& p = lower->at(points_key);
    if (!p.is_array()) throw Error(ErrorCode::wrong_type, where + ": " + points_key + " must be an array");
    for (size_t i = 0; i < p.size(); ++i) c.points.push_back(read_point(p[i], model, std::string(points_key) + "[" + std::to_string(i) + "]"));
  }
}

// Candidate formats (docs/diff.md §1): a shape document {"outer", "holes"}; a list of them; a
// region {"faces", "edges", "points"}; packoracle's own {"nfp": {"closure", "cracks"}} or
// {"ifp": REGION} documents.
Candidate read_candidate(const std::string& path, NumberModel model, long first_item) {
  const Json doc = read_json_file(path);
  Candidate c;
  if (doc.is_array()) {
    read_region_into(doc, model, first_item, path, c, "", "", nullptr);
  } else if (doc.is_object() && doc.contains("outer")) {
    c.faces.push_back(read_shape(doc, model, first_item, path));
  } else if (doc.is_object() && doc.contains("faces")) {
    check_keys(doc, {"faces", "edges", "points"}, path);
    read_region_into(doc.at("faces"), model, first_item, path + ".faces", c, "edges", "points", &doc);
  } else if (doc.is_object() && doc.contains("nfp")) {
    const Json& n = doc.at("nfp");
    check_keys(n, {"closure", "cracks"}, path + ".nfp");
    const Json& cl = require(n, "closure", path + ".nfp");
    check_keys(cl, {"faces", "edges", "points"}, path + ".nfp.closure");
    const Json empty = Json::object();
    read_region_into(require(cl, "faces", path + ".nfp.closure"), model, first_item, path + ".nfp.closure.faces", c,
                     "edges", "points", n.contains("cracks") ? &n.at("cracks") : &empty);
  } else if (doc.is_object() && doc.contains("ifp")) {
    const Json& r = doc.at("ifp");
    check_keys(r, {"faces", "edges", "points"}, path + ".ifp");
    read_region_into(require(r, "faces", path + ".ifp"), model, first_item, path + ".ifp.faces", c, "edges", "points", &r);
  } else {
    throw Error(ErrorCode::wrong_type,
                path + ": a candidate is a shape {\"outer\", ...}, a list of shapes, a region {\"faces\", ...}, or an "
                       "{\"nfp\": ...} / {\"ifp\": ...} document");
  }
  return c;
}

struct Common {
  std::string output = "-", numbers = "decimal";
};

void add_common(CLI::App* sub, Common& c) {
  sub->add_option("-o,--output", c.output, "output JSON file (- = stdout)");
  add_numbers_option(sub, c.numbers);
}

void check_stdin(std::initializer_list<const std::string*> inputs) {
  int n = 0;
  for (const std::string* s : inputs) n += (*s == "-");
  if (n > 1) throw Error(ErrorCode::invalid_argument, "at most one input may be '-' (standard input)");
}

ExitCode write_diff(const std::string& output, const diff2d::DiffResult& r, const char* ev_free, const char* ev_blocked,
                    OrderedJson extra) {
  OrderedJson body = to_json(r, ev_free, ev_blocked);
  for (auto it = extra.begin(); it != extra.end(); ++it) body[it.key()] = it.value();
  OrderedJson doc = OrderedJson::object();
  doc["diff"] = std::move(body);
  write_text_file(output, dump(doc));
  return r.equal ? ExitCode::ok : ExitCode::negative;
}

// --- diff nfp -----------------------------------------------------------------------------------
void add_diff_nfp(CLI::App* parent, Runner& runner) {
  struct Opts : Common {
    std::string fixed, moving, candidate, against, grid = "1";
    bool closed = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = parent->add_subcommand(
      "nfp", "A fast packer's NFP against the exact overlap locus: false-free / false-blocked regions, lost cracks");
  sub->add_option("FIXED", o->fixed, "fixed shape A (error item 0)")->required();
  sub->add_option("MOVING", o->moving, "moving shape B, reference point = its origin (error item 1)")->required();
  sub->add_option("CANDIDATE", o->candidate,
                  "candidate NFP: shape, list of shapes, region, or an {\"nfp\": ...} document (items 2, 3, ...)");
  sub->add_option("--against", o->against, "build the candidate with this back-end instead of reading one")
      ->check(CLI::IsMember({"clipper1"}));
  sub->add_option("--grid", o->grid, "--against clipper1: coordinates times G, rounded to integers (default 1)");
  sub->add_flag("--closed", o->closed,
                "the packer forbids the CLOSED candidate (touching counts as overlap); default: its interior only");
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      check_stdin({&o->fixed, &o->moving, &o->candidate});
      if (o->candidate.empty() == o->against.empty())
        throw Error(ErrorCode::invalid_argument, "diff nfp needs exactly one of CANDIDATE and --against clipper1");
      const NumberModel model = parse_number_model(o->numbers);
      const Polygon a = read_shape(read_json_file(o->fixed), model, 0, o->fixed);
      const Polygon b = read_shape(read_json_file(o->moving), model, 1, o->moving);
      Candidate c;
      OrderedJson extra = OrderedJson::object();
      if (!o->against.empty()) {
        const Rational g = parse_exact(o->grid);
        c = diff2d::clipper1_nfp(a, b, g);
        OrderedJson ag = OrderedJson::object();
        ag["backend"] = o->against;
        ag["grid"] = to_json(g);
        extra["against"] = std::move(ag);
      } else {
        c = read_candidate(o->candidate, model, 2);
      }
      const auto r = diff2d::diff_nfp(a, b, c, o->closed ? diff2d::Interpretation::closed : diff2d::Interpretation::open);
      return write_diff(o->output, r, "overlap_point", nullptr, std::move(extra));
    };
  });
}

// --- diff ifp -----------------------------------------------------------------------------------
void add_diff_ifp(CLI::App* parent, Runner& runner) {
  struct Opts : Common {
    std::string sheet, moving, candidate;
    bool hull = false, open = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = parent->add_subcommand(
      "ifp", "A fast packer's IFP against the exact closed IFP {p : B+p ⊆ S}: false-free / false-blocked regions");
  sub->add_option("SHEET", o->sheet, "sheet S (error item -1)")->required();
  sub->add_option("MOVING", o->moving, "moving shape B, reference point = its origin (error item 0)")->required();
  sub->add_option("CANDIDATE", o->candidate,
                  "candidate IFP: shape, list of shapes, region, or an {\"ifp\": ...} document (items 1, 2, ...)");
  sub->add_flag("--hull", o->hull, "the candidate is the hull-vertex IFP ∩_v (S − v) (`packoracle ifp --hull`)");
  sub->add_flag("--open", o->open, "the packer allows only the candidate's interior; default: the closed candidate");
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      check_stdin({&o->sheet, &o->moving, &o->candidate});
      if (o->candidate.empty() == !o->hull)
        throw Error(ErrorCode::invalid_argument, "diff ifp needs exactly one of CANDIDATE and --hull");
      const NumberModel model = parse_number_model(o->numbers);
      const Polygon s = read_shape(read_json_file(o->sheet), model, -1, o->sheet);
      const Polygon b = read_shape(read_json_file(o->moving), model, 0, o->moving);
      OrderedJson extra = OrderedJson::object();
      Candidate c;
      if (o->hull) {
        c = diff2d::candidate_of(ifp_hull(s, b));
        OrderedJson ag = OrderedJson::object();
        ag["backend"] = "hull";
        extra["against"] = std::move(ag);
      } else {
        c = read_candidate(o->candidate, model, 1);
      }
      const auto r = diff2d::diff_ifp(s, b, c, o->open ? diff2d::Interpretation::open : diff2d::Interpretation::closed);
      return write_diff(o->output, r, "outside_point", nullptr, std::move(extra));
    };
  });
}


// --- diff esicup-xml ----------------------------------------------------------------------------
// The dataset's own NFPs / IFPs against the exact ones (docs/diff.md §4). Reference point: each
// polygon (after its quarter turn) translated so that its bounding box starts at (0, 0)
// (--reference bbox-min, what the files use) or as written (--reference origin).
struct XmlOutcome {
  std::string status;  // equal | within_rounding | beyond_rounding | invalid
  diff2d::DiffResult diff;
  std::optional<Point2> beyond;
  bool extent_differs = false;
  std::string message;
};

std::vector<Segment2> boundary_of(const Region& r) {
  std::vector<Segment2> out;
  for (const Polygon& f : r.faces) append_boundary_segments(f, out);
  out.insert(out.end(), r.edges.begin(), r.edges.end());
  for (const Point2& p : r.points) out.push_back({p, p});
  return out;
}

XmlOutcome xml_entry(const esicup::XmlDocument& doc, const esicup::PairEntry& e, bool is_nfp, bool bbox_min,
                     const Rational& tol) {
  XmlOutcome out;
  const std::string where = std::string(is_nfp ? "nfp " : "ifp ") + e.static_id + "/" + e.orbiting_id;
  try {
    if (e.static_mirror != "none" || e.orbiting_mirror != "none")
      throw Error(ErrorCode::invalid_argument, where + ": mirrored polygons are not supported");
    auto ring = [&](const std::string& id) -> const Ring& {
      auto it = doc.polygons.find(id);
      if (it == doc.polygons.end()) throw Error(ErrorCode::invalid_argument, where + ": no polygon " + id);
      return it->second;
    };
    const Polygon a = esicup::posed_polygon(ring(e.static_id), e.static_angle, is_nfp && bbox_min, where);
    const Polygon b = esicup::posed_polygon(ring(e.orbiting_id), e.orbiting_angle, bbox_min, where);
    diff2d::Candidate c;
    c.faces.push_back(make_polygon(ring(e.result_id), {}));
    // extents do not depend on the reference point: NFP width = width(A) + width(B), IFP width =
    // width(S) − width(B); each printed extreme vertex is off by ≤ tol
    const Box2 ba = bounding_box(a), bb = bounding_box(b), bc = bounding_box(c.faces[0]);
    const Rational sgn = is_nfp ? 1 : -1;
    const Rational wx = ba.max.x - ba.min.x + sgn * (bb.max.x - bb.min.x), wy = ba.max.y - ba.min.y + sgn * (bb.max.y - bb.min.y);
    out.extent_differs = abs(bc.max.x - bc.min.x - wx) > 2 * tol || abs(bc.max.y - bc.min.y - wy) > 2 * tol;
    std::vector<Segment2> boundary;
    if (is_nfp) {
      const Nfp n = nfp(a, b);
      out.diff = diff2d::diff_nfp(a, b, n, c, diff2d::Interpretation::open);
      Region r{n.closure, n.crack_edges, n.crack_points};
      boundary = boundary_of(r);
    } else {
      const Region i = ifp(a, b);
      out.diff = diff2d::diff_ifp(a, b, i, c, diff2d::Interpretation::closed);
      boundary = boundary_of(i);
    }
    if (out.diff.equal) {
      out.status = "equal";
      return out;
    }
    out.beyond = diff2d::outside_neighbourhood(out.diff.false_free.region, boundary, tol);
    if (!out.beyond) out.beyond = diff2d::outside_neighbourhood(out.diff.false_blocked.region, boundary, tol);
    out.status = out.beyond ? "beyond_rounding" : "within_rounding";
  } catch (const Error& err) {
    if (err.code() == ErrorCode::internal) throw;
    out.status = "invalid";
    out.message = err.message();
  }
  return out;
}

OrderedJson xml_section(const esicup::XmlDocument& doc, const std::vector<esicup::PairEntry>& entries, bool is_nfp,
                        bool bbox_min, const Rational& tol) {
  OrderedJson list = OrderedJson::array();
  std::map<std::string, long> counts{{"equal", 0}, {"within_rounding", 0}, {"beyond_rounding", 0}, {"invalid", 0}};
  long extent = 0;
  Rational max_ff = 0, max_fb = 0;
  for (const esicup::PairEntry& e : entries) {
    const XmlOutcome o = xml_entry(doc, e, is_nfp, bbox_min, tol);
    ++counts[o.status];
    extent += o.extent_differs;
    if (o.status == "equal") continue;
    OrderedJson j = OrderedJson::object();
    j["static"] = e.static_id;
    j["static_angle"] = to_json(e.static_angle);
    j["orbiting"] = e.orbiting_id;
    j["orbiting_angle"] = to_json(e.orbiting_angle);
    j["result"] = e.result_id;
    j["status"] = o.status;
    j["extent_differs"] = o.extent_differs;
    if (o.status == "invalid") {
      j["message"] = o.message;
    } else {
      max_ff = std::max(max_ff, o.diff.false_free.area);
      max_fb = std::max(max_fb, o.diff.false_blocked.area);
      j["false_free_area"] = to_json(o.diff.false_free.area);
      j["false_free_area_double"] = to_double(o.diff.false_free.area);
      j["false_blocked_area"] = to_json(o.diff.false_blocked.area);
      j["false_blocked_area_double"] = to_double(o.diff.false_blocked.area);
      j["false_free_witness"] = o.diff.false_free.witness ? to_json(*o.diff.false_free.witness) : OrderedJson(nullptr);
      j["false_blocked_witness"] = o.diff.false_blocked.witness ? to_json(*o.diff.false_blocked.witness) : OrderedJson(nullptr);
      j["lost_edges"] = o.diff.lost_edges.size();
      j["lost_points"] = o.diff.lost_points.size();
      j["beyond_witness"] = o.beyond ? to_json(*o.beyond) : OrderedJson(nullptr);
    }
    list.push_back(std::move(j));
  }
  OrderedJson s = OrderedJson::object();
  s["total"] = entries.size();
  for (const char* k : {"equal", "within_rounding", "beyond_rounding", "invalid"}) s[k] = counts[k];
  s["extent_differs"] = extent;
  s["max_false_free_area"] = to_json(max_ff);
  s["max_false_free_area_double"] = to_double(max_ff);
  s["max_false_blocked_area"] = to_json(max_fb);
  s["max_false_blocked_area_double"] = to_double(max_fb);
  s["entries"] = std::move(list);
  return s;
}

void add_diff_xml(CLI::App* parent, Runner& runner) {
  struct Opts : Common {
    std::string file, tolerance = "0.005", reference = "bbox-min";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = parent->add_subcommand(
      "esicup-xml", "The ESICUP XML's own NFPs and IFPs against the exact ones; wrong beyond rounding = outside the "
                    "tolerance box of the exact boundary (docs/diff.md §4); exit 0 when none is");
  sub->add_option("FILE", o->file, "ESICUP nesting XML")->required();
  sub->add_option("--tolerance", o->tolerance, "per-coordinate rounding of the printed vertices (default 0.005, 2 decimals)");
  sub->add_option("--reference", o->reference, "reference point of each polygon: bbox-min (default) or origin")
      ->check(CLI::IsMember({"bbox-min", "origin"}));
  sub->add_option("-o,--output", o->output, "output JSON file (- = stdout)");
  sub->callback([o, &runner] {
    runner.action = [o] {
      const Rational tol = parse_exact(o->tolerance);
      if (tol <= 0) throw Error(ErrorCode::invalid_argument, "--tolerance must be > 0");
      const esicup::XmlDocument doc = esicup::read_xml(o->file);
      const bool bbox_min = o->reference == "bbox-min";
      OrderedJson body = OrderedJson::object();
      body["file"] = o->file;
      body["name"] = doc.name;
      body["tolerance"] = to_json(tol);
      body["reference"] = o->reference;
      body["nfps"] = xml_section(doc, doc.nfps, true, bbox_min, tol);
      body["ifps"] = xml_section(doc, doc.ifps, false, bbox_min, tol);
      const bool bad = body["nfps"]["beyond_rounding"].get<long>() + body["ifps"]["beyond_rounding"].get<long>() +
                           body["nfps"]["invalid"].get<long>() + body["ifps"]["invalid"].get<long>() > 0;
      OrderedJson doc_out = OrderedJson::object();
      doc_out["esicup_xml"] = std::move(body);
      write_text_file(o->output, dump(doc_out));
      return bad ? ExitCode::negative : ExitCode::ok;
    };
  });
}

// --- diff clipper-sweep -------------------------------------------------------------------------
// `diff nfp --against clipper1` over all part pairs of a jagua-rs strip instance, enumerated as
// benchmarks/bench_nfp.cpp does: A = item i at 0°, B = item j at r·90°, r = 0..3 (docs/diff.md §3).
void add_diff_sweep(CLI::App* parent, Runner& runner) {
  struct Opts : Common {
    std::string instance, grid = "1";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = parent->add_subcommand(
      "clipper-sweep", "diff nfp --against clipper1 over every (i, j, quarter turn) part pair of a jagua-rs instance");
  sub->add_option("INSTANCE", o->instance, "jagua-rs / sparrow strip-packing instance (JSON)")->required();
  sub->add_option("--grid", o->grid, "Clipper grid G (coordinates times G, rounded)");
  sub->add_option("-o,--output", o->output, "output JSON file (- = stdout)");
  sub->callback([o, &runner] {
    runner.action = [o] {
      const Rational g = parse_exact(o->grid);
      // the items of the jagua-rs instance (read by nest's reader), each translated so that its
      // bounding box starts at (0, 0), as benchmarks/bench_nfp.cpp enumerates them
      const nest::Instance in = nest::read_instance(o->instance, certify::InputFormat::jagua, NumberModel::decimal);
      std::vector<Polygon> shapes;
      for (const certify::ItemType& t : in.layout.items) {
        const Box2 b = bounding_box(t.shape);
        shapes.push_back(translated(t.shape, Point2{-b.min.x, -b.min.y}));
      }
      const size_t m = shapes.size();
      long pairs = 0, with_ff = 0, with_fb = 0, with_lost = 0, equal = 0;
      Rational max_ff = 0, max_fb = 0, max_ff_rel = 0, max_fb_rel = 0;
      OrderedJson list = OrderedJson::array();
      for (size_t i = 0; i < m; ++i)
        for (size_t j = 0; j < m; ++j)
          for (int r = 0; r < 4; ++r) {
            const Polygon& a = shapes[i];
            const Polygon b = rotated_quarter_turns(shapes[j], r);
            const Nfp n = nfp(a, b);
            const auto d = diff2d::diff_nfp(a, b, n, diff2d::clipper1_nfp(a, b, g), diff2d::Interpretation::open);
            ++pairs;
            equal += d.equal;
            const Rational exact_area = total_area(n.closure);
            with_ff += d.false_free.area > 0;
            with_fb += d.false_blocked.area > 0;
            with_lost += !d.lost_edges.empty() || !d.lost_points.empty();
            max_ff = std::max(max_ff, d.false_free.area);
            max_fb = std::max(max_fb, d.false_blocked.area);
            max_ff_rel = std::max(max_ff_rel, Rational(d.false_free.area / exact_area));
            max_fb_rel = std::max(max_fb_rel, Rational(d.false_blocked.area / exact_area));
            if (d.equal) continue;
            OrderedJson e = OrderedJson::object();
            e["i"] = i;
            e["j"] = j;
            e["rotation"] = 90 * r;
            e["false_free_area"] = to_json(d.false_free.area);
            e["false_free_area_double"] = to_double(d.false_free.area);
            e["false_blocked_area"] = to_json(d.false_blocked.area);
            e["false_blocked_area_double"] = to_double(d.false_blocked.area);
            e["false_free_lower_dim"] = d.false_free.region.edges.size() + d.false_free.region.points.size();
            e["false_blocked_lower_dim"] = d.false_blocked.region.edges.size() + d.false_blocked.region.points.size();
            e["lost_edges"] = d.lost_edges.size();
            e["lost_points"] = d.lost_points.size();
            e["false_free_witness"] = d.false_free.witness ? to_json(*d.false_free.witness) : OrderedJson(nullptr);
            e["exact_area"] = to_json(exact_area);
            list.push_back(std::move(e));
          }
      OrderedJson s = OrderedJson::object();
      s["instance"] = in.layout.name;
      s["grid"] = to_json(g);
      s["pairs"] = pairs;
      s["equal"] = equal;
      s["with_false_free_area"] = with_ff;
      s["with_false_blocked_area"] = with_fb;
      s["with_lost_cracks"] = with_lost;
      s["max_false_free_area"] = to_json(max_ff);
      s["max_false_free_area_double"] = to_double(max_ff);
      s["max_false_blocked_area"] = to_json(max_fb);
      s["max_false_blocked_area_double"] = to_double(max_fb);
      s["max_false_free_relative_double"] = to_double(max_ff_rel);
      s["max_false_blocked_relative_double"] = to_double(max_fb_rel);
      s["different"] = std::move(list);
      OrderedJson doc = OrderedJson::object();
      doc["clipper_sweep"] = std::move(s);
      write_text_file(o->output, dump(doc));
      return equal == pairs ? ExitCode::ok : ExitCode::negative;
    };
  });
}

// --- diff layout --------------------------------------------------------------------------------
// One picture per step: sheet, earlier parts, F_k (faces orange, segments / points green), the part
// at its position (blue, red when outside F_k) and p* (red marker).
void write_step_svgs(const std::string& dir, const std::string& name, const Polygon& sheet,
                     const std::vector<Polygon>& placed, const diff2d::LayoutDiff& d) {
  std::string stem;
  for (char ch : name) stem += (std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_');
  for (size_t k = 0; k < d.steps.size(); ++k) {
    const diff2d::LayoutStep& st = d.steps[k];
    svg::SvgDocument pic("diff layout " + name + ": step " + std::to_string(k));
    pic.add_note(st.in_feasible ? "position in F (dimension " + std::to_string(st.position_dimension) + ")"
                                : "position NOT in F");
    if (st.bottom_left)
      pic.add_note("p* = (" + to_string(st.bottom_left->x) + ", " + to_string(st.bottom_left->y) + "), displacement (" +
                   to_string(st.displacement->x) + ", " + to_string(st.displacement->y) + ")");
    pic.begin_layer("sheet");
    svg::Style sh = svg::Style::face("#d9d9d9", 0.7);
    sh.stroke = "#4d4d4d";
    pic.add_polygon(sheet, sh);
    pic.begin_layer("earlier");
    for (size_t j = 0; j < k; ++j) pic.add_polygon(placed[j], svg::Style::face("#7f7f7f", 0.6), std::to_string(j));
    pic.begin_layer("F");
    pic.add_region(st.feasible, svg::Style::face("#ff7f0e", 0.45), svg::Style::line("#2ca02c", 4), svg::Style::marker("#2ca02c", 6));
    pic.begin_layer("part");
    pic.add_polygon(placed[k], svg::Style::outline(st.in_feasible ? "#1f77b4" : "#d62728", 2.0, "6 3"), "part " + std::to_string(k));
    if (st.bottom_left) pic.add_point(*st.bottom_left, svg::Style::marker("#d62728", 4), "p*");
    pic.write(dir + "/" + stem + "_step" + std::to_string(k) + ".svg");
  }
}

void add_diff_layout(CLI::App* parent, Runner& runner) {
  struct Opts : Common {
    std::string instance, layout, name, format = "json", svg_dir;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = parent->add_subcommand(
      "layout", "Replay a placement sequence against the exact feasible set F and its bottom-left point (docs/diff.md §6)");
  sub->add_option("INSTANCE", o->instance,
                  "the instance (jagua-rs) or a self-contained layout (Frahan fixture, packoracle layout)")->required();
  sub->add_option("LAYOUT", o->layout, "the solution (jagua-rs ExtSPSolution) when INSTANCE is an instance");
  sub->add_option("--layout", o->name, "Frahan: the claimed layout to replay (default: every one)");
  sub->add_option("--format", o->format, "json (default) or text")->check(CLI::IsMember({"json", "text"}));
  sub->add_option("--svg-dir", o->svg_dir, "write one SVG per step into this (existing) directory");
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      certify::ReadRequest rq;
      rq.numbers = parse_number_model(o->numbers);
      if (o->layout.empty()) {
        rq.layout_path = o->instance;
      } else {
        rq.layout_path = o->layout;
        rq.instance_path = o->instance;
      }
      if (!o->name.empty()) rq.layout_name = o->name;
      OrderedJson all = OrderedJson::array();
      std::string text;
      bool clean = true;
      for (const certify::Layout& L : certify::read_layouts(rq)) {
        if (L.containers.size() != 1)
          throw Error(ErrorCode::invalid_argument, "diff layout: exactly one container (sheet or strip) is supported");
        std::vector<Polygon> placed;
        for (const certify::Placement& p : L.placements) {
          if (p.placed) {
            placed.push_back(*p.placed);
            continue;
          }
          const Rational k = p.rotation_deg / 90;
          if (k.get_den() != 1) throw Error(ErrorCode::invalid_argument, "diff layout: only quarter-turn rotations are supported");
          placed.push_back(translated(rotated_quarter_turns(L.items.at(p.item).shape, static_cast<int>(((k.get_num().get_si() % 4) + 4) % 4)),
                                      p.translation));
        }
        const diff2d::LayoutDiff d = diff2d::diff_layout(L.containers[0].shape, placed);
        clean = clean && d.steps_outside_f == 0 && d.steps_not_bottom_left == 0;
        if (!o->svg_dir.empty()) write_step_svgs(o->svg_dir, L.name, L.containers[0].shape, placed, d);
        OrderedJson j = OrderedJson::object();
        j["layout"] = L.name;
        OrderedJson body = to_json(d);
        for (auto it = body.begin(); it != body.end(); ++it) j[it.key()] = it.value();
        all.push_back(std::move(j));
        text += "# " + L.name + "\n" + to_text(d);
      }
      if (o->format == "text") {
        write_text_file(o->output, text);
      } else {
        OrderedJson doc = OrderedJson::object();
        doc["diff_layout"] = std::move(all);
        write_text_file(o->output, dump(doc));
      }
      return clean ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace

void add_diff_command(CLI::App& app, Runner& runner) {
  CLI::App* diff = app.add_subcommand("diff", "A fast packer's NFP / IFP / layout against the exact ones (docs/diff.md)");
  diff->require_subcommand(1);
  add_diff_nfp(diff, runner);
  add_diff_ifp(diff, runner);
  add_diff_xml(diff, runner);
  add_diff_sweep(diff, runner);
  add_diff_layout(diff, runner);
}

}  // namespace packoracle::cli
