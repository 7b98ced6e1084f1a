// Readers / writers of the 2D kernel values (issue #9; docs/formats.md): formatting only.
#include "packoracle/geometry2d_json.hpp"

#include "packoracle/error.hpp"

namespace packoracle {

namespace {
constexpr long kSheetItem = -1;  // error item numbering of docs/formats.md
}  // namespace

OrderedJson validate_document(const Polygon& shape, NumberModel numbers) {
  OrderedJson doc = OrderedJson::object();
  doc["valid"] = true;
  doc["numbers"] = to_string(numbers);
  doc["shape"] = to_json(shape);
  const Rational a = area(shape);
  put_exact(doc, "area", a);
  return doc;
}

std::pair<Region, Region> canonical_nfp_regions(const Nfp& n) {
  Region closure;
  closure.faces = n.closure;
  canonicalize(closure);
  Region cracks;
  cracks.edges = n.crack_edges;
  cracks.points = n.crack_points;
  canonicalize(cracks);
  return {std::move(closure), std::move(cracks)};
}

OrderedJson to_json(const Nfp& n) {
  const auto [closure, cracks] = canonical_nfp_regions(n);
  OrderedJson c = to_json(cracks);
  OrderedJson cr = OrderedJson::object();
  cr["edges"] = c["edges"];
  cr["points"] = c["points"];
  OrderedJson body = OrderedJson::object();
  body["closure"] = to_json(closure);
  body["cracks"] = std::move(cr);
  return body;
}

OrderedJson nfp_document(const Nfp& n) {
  OrderedJson doc = OrderedJson::object();
  doc["nfp"] = to_json(n);
  return doc;
}

OrderedJson ifp_document(const Region& ifp) {
  Region r = ifp;
  canonicalize(r);
  OrderedJson doc = OrderedJson::object();
  doc["ifp"] = to_json(r);
  return doc;
}

OrderedJson to_json(const FeasibleResult& res, const Rational& clearance) {
  Region f = res.feasible;
  canonicalize(f);
  if (f.empty() != !res.bottom_left)
    throw Error(ErrorCode::internal, "feasible_set: bottom_left present iff F non-empty violated");
  OrderedJson doc = OrderedJson::object();
  doc["feasible"] = to_json(f);
  doc["bottom_left"] = res.bottom_left ? to_json(*res.bottom_left) : OrderedJson(nullptr);
  // the double beside the exact value (design card), for display only
  doc["bottom_left_double"] = res.bottom_left ? OrderedJson::array({to_double(res.bottom_left->x), to_double(res.bottom_left->y)})
                                              : OrderedJson(nullptr);
  doc["dimension"] = res.bottom_left ? OrderedJson(res.dimension) : OrderedJson(nullptr);
  doc["exact"] = res.exact;
  doc["clearance"] = to_json(clearance);
  if (!res.decided) {  // σ > 0, nothing found, emptiness not proven (issue #14 item 4): exit 4
    doc["verdict"] = "undecided";
    doc["reason"] = res.undecided_reason;
  }
  return doc;
}

FeasibleProblem read_feasible_problem(const Json& doc_in, NumberModel model, const std::string& w) {
  check_keys(doc_in, {"sheet", "obstacles", "moving", "clearance"}, w);
  FeasibleProblem pb;
  pb.sheet = read_shape(require(doc_in, "sheet", w), model, kSheetItem, w + ".sheet");
  long n = 0;
  if (doc_in.contains("obstacles")) {
    const Json& obs = doc_in.at("obstacles");
    if (!obs.is_array()) throw Error(ErrorCode::wrong_type, w + ".obstacles must be an array of shapes");
    n = static_cast<long>(obs.size());
    for (long i = 0; i < n; ++i)
      pb.obstacles.push_back(read_shape(obs[i], model, i, w + ".obstacles[" + std::to_string(i) + "]"));
  }
  pb.moving = read_shape(require(doc_in, "moving", w), model, n, w + ".moving");
  if (doc_in.contains("clearance")) {
    pb.clearance = read_number(doc_in.at("clearance"), model, w + ".clearance");
    if (pb.clearance < 0)
      throw Error(ErrorCode::invalid_argument, w + ".clearance must be >= 0, got " + to_string(pb.clearance));
  }
  return pb;
}

}  // namespace packoracle
