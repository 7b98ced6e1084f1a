// `packoracle diff nfp | ifp` (issue #8): a fast packer's NFP / IFP against the exact one
// (docs/diff.md). Exit 0 when equal, 1 when not.
//
// Error items: `diff nfp` FIXED 0, MOVING 1, candidate polygons 2, 3, ...; `diff ifp` SHEET -1,
// MOVING 0, candidate polygons 1, 2, ...
#include <memory>

#include "packoracle/diff2d.hpp"
#include "packoracle/diff_json.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/nest2d.hpp"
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

}  // namespace

void add_diff_command(CLI::App& app, Runner& runner) {
  CLI::App* diff = app.add_subcommand("diff", "A fast packer's NFP / IFP / layout against the exact ones (docs/diff.md)");
  diff->require_subcommand(1);
  add_diff_nfp(diff, runner);
  add_diff_ifp(diff, runner);
}

}  // namespace packoracle::cli
