// `packoracle nfp | ifp | feasible` (issue #2, kernels 1–4): the exact 2D kernels of §1.2–1.5 as
// commands, with their JSON documents (docs/formats.md) and optional SVG pictures.
//
// Item numbering in error documents (docs/formats.md, "Error document"): the sheet is item -1,
// obstacles are items 0..n-1 (their index in "obstacles"), the moving part is item n. So
// `nfp FIXED MOVING` has FIXED = item 0, MOVING = item 1; `ifp SHEET MOVING` has SHEET = -1,
// MOVING = 0.
#include <algorithm>
#include <memory>

#include "packoracle/geometry2d_json.hpp"
#include "packoracle/svg.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

constexpr long kSheetItem = -1;

struct Common {
  std::string output = "-", numbers = "decimal", svg;
};

void add_common(CLI::App* sub, Common& c) {
  sub->add_option("-o,--output", c.output, "output JSON file (- = stdout)");
  add_numbers_option(sub, c.numbers);
  sub->add_option("--svg", c.svg, "also write an SVG picture of the inputs and the result to this file");
}

// The JSON document and the picture cannot both go to standard output.
void check_outputs(const Common& c) {
  if (c.svg == "-" && c.output == "-")
    throw Error(ErrorCode::invalid_argument, "--svg - needs -o FILE (both would go to standard output)");
}

// Only one input can come from standard input.
void check_stdin(std::initializer_list<const std::string*> inputs) {
  int n = 0;
  for (const std::string* s : inputs) n += (*s == "-");
  if (n > 1) throw Error(ErrorCode::invalid_argument, "at most one input may be '-' (standard input)");
}

Polygon read_shape_file(const std::string& path, NumberModel model, long item) {
  return read_shape(read_json_file(path), model, item, path);
}

std::string exact_point_text(const Point2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

// Colours (colour-blind-safe-ish palette): inputs grey/blue outlines, results orange/purple, lower-
// dimensional parts green (feasible) or red (cracks of the overlap locus), bottom-left red.
const char* kFixed = "#7f7f7f";
const char* kSheet = "#4d4d4d";
const char* kMoving = "#1f77b4";
const char* kResult = "#ff7f0e";
const char* kLowDim = "#2ca02c";
const char* kBottomLeft = "#d62728";

void draw_moving_at(svg::SvgDocument& doc, const Polygon& moving, const Point2& at, const std::string& label) {
  doc.add_polygon(translated(moving, at), svg::Style::outline(kMoving, 2.0, "6 3"), label);
}

void draw_region_result(svg::SvgDocument& doc, const Region& r, const std::string& what) {
  doc.begin_layer(what);
  svg::Style face = svg::Style::face(kResult, 0.45);
  doc.add_region(r, face, svg::Style::line(kLowDim, 5), svg::Style::marker(kLowDim, 8));
  doc.add_legend(svg::LegendKind::face, face, what + ": 2D faces (" + std::to_string(r.faces.size()) + ")");
  doc.add_legend(svg::LegendKind::line, svg::Style::line(kLowDim, 5),
                 what + ": isolated segments (" + std::to_string(r.edges.size()) + ")");
  doc.add_legend(svg::LegendKind::marker, svg::Style::marker(kLowDim, 8),
                 what + ": isolated points (" + std::to_string(r.points.size()) + ")");
}

// --- nfp ----------------------------------------------------------------------------------------
void add_nfp(CLI::App& app, Runner& runner) {
  struct Opts : Common {
    std::string fixed, moving;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "nfp", "No-fit polygon NFP(A,B) = A ⊕ (−B) with its cracks (§1.2): B+p overlaps A iff p ∈ int(closure) minus cracks");
  sub->add_option("FIXED", o->fixed, "fixed shape A (JSON shape document; - = stdin); error item 0")->required();
  sub->add_option("MOVING", o->moving, "moving shape B (reference point = its origin); error item 1")->required();
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      check_stdin({&o->fixed, &o->moving});
      check_outputs(*o);
      const NumberModel model = parse_number_model(o->numbers);
      const Polygon a = read_shape_file(o->fixed, model, 0);
      const Polygon b = read_shape_file(o->moving, model, 1);
      const Nfp n = nfp(a, b);
      write_text_file(o->output, dump(nfp_document(n)));
      if (!o->svg.empty()) {
        const auto [closure, cracks] = canonical_nfp_regions(n);  // canonical order, as written
        svg::SvgDocument pic("NFP(A, B) = A ⊕ (−B): B+p overlaps A iff p ∈ int(closure) \\ cracks");
        pic.add_note("A = " + o->fixed + ", B = " + o->moving + ", numbers = " + to_string(model));
        pic.add_note(std::to_string(closure.faces.size()) + " closure face(s), " + std::to_string(cracks.edges.size()) +
                     " crack segment(s), " + std::to_string(cracks.points.size()) + " crack point(s)");
        pic.begin_layer("closure");
        const svg::Style face = svg::Style::face(kResult, 0.35);
        for (const Polygon& f : closure.faces) pic.add_polygon(f, face);
        pic.begin_layer("fixed");
        const svg::Style fixed = svg::Style::face(kFixed, 0.55);
        pic.add_polygon(a, fixed, "A");
        pic.begin_layer("moving");
        draw_moving_at(pic, b, Point2{0, 0}, "B at p = 0");
        pic.begin_layer("cracks");
        const svg::Style crack_line = svg::Style::line(kLowDim, 5), crack_point = svg::Style::marker(kLowDim, 6);
        for (const Segment2& s : cracks.edges) pic.add_segment(s.a, s.b, crack_line, "crack");
        for (const Point2& p : cracks.points) pic.add_point(p, crack_point, exact_point_text(p));
        pic.add_point(Point2{0, 0}, svg::Style::marker("#000000", 3), "origin");
        pic.add_legend(svg::LegendKind::face, fixed, "A (fixed)");
        pic.add_legend(svg::LegendKind::face, svg::Style::outline(kMoving, 2.0, "6 3"), "B at p = 0 (reference point)");
        pic.add_legend(svg::LegendKind::face, face, "NFP closure");
        pic.add_legend(svg::LegendKind::line, crack_line, "crack segment: B+p only touches A");
        pic.add_legend(svg::LegendKind::marker, crack_point, "crack point: B+p only touches A");
        pic.write(o->svg);
      }
      return ExitCode::ok;
    };
  });
}

// --- ifp ----------------------------------------------------------------------------------------
void add_ifp(CLI::App& app, Runner& runner) {
  struct Opts : Common {
    std::string sheet, moving;
    bool hull = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "ifp", "Inner-fit polygon IFP(S,B) = {p : B+p ⊆ S} as a closed set with its segments and points (§1.3); exit 1 when empty");
  sub->add_option("SHEET", o->sheet, "sheet S (JSON shape document, holes allowed; - = stdin); error item -1")->required();
  sub->add_option("MOVING", o->moving, "moving shape B (reference point = its origin); error item 0")->required();
  sub->add_flag("--hull", o->hull,
                "the convex-hull-vertex approximation ∩_v (S − v) fast packers use (NOT a subset of the IFP on concave sheets)");
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      check_stdin({&o->sheet, &o->moving});
      check_outputs(*o);
      const NumberModel model = parse_number_model(o->numbers);
      const Polygon s = read_shape_file(o->sheet, model, kSheetItem);
      const Polygon b = read_shape_file(o->moving, model, 0);
      Region r = o->hull ? ifp_hull(s, b) : ifp(s, b);
      canonicalize(r);
      write_text_file(o->output, dump(ifp_document(r)));
      if (!o->svg.empty()) {
        const std::string what = o->hull ? "hull IFP" : "IFP";
        svg::SvgDocument pic(o->hull ? "Hull-vertex IFP ∩_v (S − v) (approximation, --hull)"
                                     : "IFP(S, B) = {p : B+p ⊆ S} (closed, with lower-dimensional parts)");
        pic.add_note("S = " + o->sheet + ", B = " + o->moving + ", numbers = " + to_string(model));
        pic.begin_layer("sheet");
        svg::Style sheet = svg::Style::face("#d9d9d9", 0.7);
        sheet.stroke = kSheet;
        pic.add_polygon(s, sheet);
        pic.add_legend(svg::LegendKind::face, sheet, "S (sheet)");
        draw_region_result(pic, r, what);
        pic.begin_layer("moving");
        const auto bl = bottom_left_point(r);
        if (bl) {
          draw_moving_at(pic, b, *bl, "B at bottom-left");
          pic.add_point(*bl, svg::Style::marker(kBottomLeft, 4), "bottom-left " + exact_point_text(*bl));
          pic.add_note("bottom-left point of the " + what + ": " + exact_point_text(*bl));
          pic.add_legend(svg::LegendKind::face, svg::Style::outline(kMoving, 2.0, "6 3"), "B placed at the bottom-left point");
          pic.add_legend(svg::LegendKind::marker, svg::Style::marker(kBottomLeft, 4), "bottom-left point");
        } else {
          draw_moving_at(pic, b, Point2{0, 0}, "B at p = 0");
          pic.add_note("the " + what + " is EMPTY: B does not fit");
        }
        pic.write(o->svg);
      }
      return r.empty() ? ExitCode::negative : ExitCode::ok;
    };
  });
}

// --- feasible -----------------------------------------------------------------------------------
void add_feasible(CLI::App& app, Runner& runner) {
  struct Opts : Common {
    std::string problem;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "feasible",
      "Closed feasible set F of a placement problem with its bottom-left point (§1.4–1.5); exit 1 when F is "
      "empty, 4 when σ > 0 and emptiness could not be proven");
  sub->add_option("PROBLEM", o->problem,
                  "{\"sheet\": SHAPE, \"obstacles\": [SHAPE...], \"moving\": SHAPE, \"clearance\": σ} (- = stdin); "
                  "error items: sheet -1, obstacles 0..n-1, moving n")
      ->required();
  add_common(sub, *o);
  sub->callback([o, &runner] {
    runner.action = [o] {
      check_outputs(*o);
      const NumberModel model = parse_number_model(o->numbers);
      const FeasibleProblem pb = read_feasible_problem(read_json_file(o->problem), model, o->problem);
      FeasibleResult res = feasible_set(pb);
      canonicalize(res.feasible);  // the SVG draws it in the written order
      write_text_file(o->output, dump(to_json(res, pb.clearance)));
      if (!o->svg.empty()) {
        svg::SvgDocument pic("Feasible set F (closed, with lower-dimensional parts) and its bottom-left point");
        pic.add_note("problem = " + o->problem + ", numbers = " + to_string(model) + ", clearance = " +
                     to_string(pb.clearance) + (res.exact ? ", exact" : ", conservative subset (exact = false)"));
        if (res.bottom_left)
          pic.add_note("bottom-left = " + exact_point_text(*res.bottom_left) + ", in a part of F of dimension " +
                       std::to_string(res.dimension));
        else if (!res.decided)
          pic.add_note("UNDECIDED: no placement found, emptiness not proven (" + res.undecided_reason + ")");
        else
          pic.add_note("F is EMPTY: the moving part cannot be placed");
        pic.begin_layer("sheet");
        svg::Style sheet = svg::Style::face("#d9d9d9", 0.7);
        sheet.stroke = kSheet;
        pic.add_polygon(pb.sheet, sheet);
        pic.add_legend(svg::LegendKind::face, sheet, "sheet");
        pic.begin_layer("obstacles");
        const svg::Style obst = svg::Style::face(kFixed, 0.7);
        for (size_t i = 0; i < pb.obstacles.size(); ++i) pic.add_polygon(pb.obstacles[i], obst, std::to_string(i));
        pic.add_legend(svg::LegendKind::face, obst, "obstacles (labelled by index)");
        draw_region_result(pic, res.feasible, "F");
        pic.begin_layer("moving");
        if (res.bottom_left) {
          draw_moving_at(pic, pb.moving, *res.bottom_left, "B at bottom-left");
          pic.add_point(*res.bottom_left, svg::Style::marker(kBottomLeft, 4),
                        "bottom-left " + exact_point_text(*res.bottom_left));
          pic.add_legend(svg::LegendKind::face, svg::Style::outline(kMoving, 2.0, "6 3"), "moving part at the bottom-left point");
          pic.add_legend(svg::LegendKind::marker, svg::Style::marker(kBottomLeft, 4), "bottom-left point");
        }
        pic.write(o->svg);
      }
      if (!res.decided) return ExitCode::undecided;
      return res.bottom_left ? ExitCode::ok : ExitCode::negative;
    };
  });
}

}  // namespace

void add_geometry2d_commands(CLI::App& app, Runner& runner) {
  add_nfp(app, runner);
  add_ifp(app, runner);
  add_feasible(app, runner);
}

}  // namespace packoracle::cli
