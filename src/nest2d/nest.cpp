// The exact reference nester (issue #8, §1.5–1.8; docs/nest.md). Bottom-left-fill over the exact
// closed feasible set F: for each part (deterministic order) and each allowed rotation,
// p* = lexicographic minimum of F under the rule; the rotation with the least p* wins (ties: the
// first allowed rotation in input order); bins: first open bin that admits the part, else a new
// bin. Speed (§1.8): the NFP of every (type, rotation, type, rotation) pair is computed once at the
// origin and translated; obstacles whose NFP box cannot meet the IFP box are skipped (exact bbox
// test); on rectangular containers the sheet is clipped to the half-plane that provably contains
// p* (docs/nest.md §4). Every result is certified by certify::certify.
// Number model: exact rationals.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <tuple>

#include "packoracle/error.hpp"
#include "packoracle/nest.hpp"
#include "packoracle/nest2d.hpp"
#include "src/nest2d/feasible_internal.hpp"
#include "src/nest2d/nest_boundary.hpp"
#include "src/nest2d/nest_internal_types.hpp"
#include "src/core/worker_threads.hpp"

namespace packoracle::nest {

namespace {

using certify::Layout;
using certify::LayoutKind;
using detail::PartRef;

struct RotShape {
  Polygon shape;  // rotated about the item's origin
  Box2 bb;
  Rational deg;
  RationalRotation rr;
};

struct Obstacle {
  size_t item, rot;
  Point2 t;
  Polygon poly;
  Box2 bb;
};

struct Bin {
  size_t container = 0;
  std::vector<Obstacle> obs;
  std::vector<Polygon> polys;
  Rational max_x;  // strips: max x of the placed parts (starts at the container's min x)
  bool any = false;
  detail::Occupancy occ;  // boundary mode: the occupied rim arcs O
};

Polygon rect(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1) {
  return make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {});
}

bool is_axis_rect(const Polygon& p) {
  if (!p.holes.empty() || p.outer.size() != 4) return false;
  const Box2 b = bounding_box(p);
  for (const Point2& v : p.outer)
    if ((v.x != b.min.x && v.x != b.max.x) || (v.y != b.min.y && v.y != b.max.y)) return false;
  return true;
}

Box2 region_box(const Region& r) {
  Box2 b;
  bool first = true;
  auto grow = [&](const Point2& p) {
    if (first) b.min = b.max = p, first = false;
    if (p.x < b.min.x) b.min.x = p.x;
    if (p.y < b.min.y) b.min.y = p.y;
    if (p.x > b.max.x) b.max.x = p.x;
    if (p.y > b.max.y) b.max.y = p.y;
  };
  for (const Polygon& f : r.faces)
    for (const Point2& v : f.outer) grow(v);
  for (const Segment2& e : r.edges) grow(e.a), grow(e.b);
  for (const Point2& p : r.points) grow(p);
  return b;
}

Nfp translated_nfp(const Nfp& n, const Point2& t) {
  Nfp o;
  o.closure.reserve(n.closure.size());
  for (const Polygon& p : n.closure) o.closure.push_back(translated(p, t));
  for (const Segment2& e : n.crack_edges) o.crack_edges.push_back({{e.a.x + t.x, e.a.y + t.y}, {e.b.x + t.x, e.b.y + t.y}});
  for (const Point2& p : n.crack_points) o.crack_points.push_back({p.x + t.x, p.y + t.y});
  return o;
}

// The immutable description of one nest run.
struct Ctx {
  const Layout& inst;
  Options opt;
  Rule rule = Rule::yx;
  LayoutKind kind = LayoutKind::sheet;
  std::vector<std::vector<RotShape>> types;
  std::vector<Polygon> sheets;  // per instance container: the sheet given to F (margin applied)
  std::vector<bool> rect;       // that sheet is an axis rectangle (clipping allowed)
  Rational clearance = 0;       // σ given to the feasible set
  Rational strip_height = 0;
  std::vector<detail::Rim> rims;             // boundary mode: per container, the rim (margin applied)
  std::vector<detail::SqrtSum> rim_lengths;  // P
  std::vector<detail::SqrtSum> perimeters;   // per item type: per(B) (rotation-invariant, exact)
  std::chrono::steady_clock::time_point deadline;
  bool has_deadline = false;
  bool expired() const { return has_deadline && std::chrono::steady_clock::now() >= deadline; }
};

// Per-order caches (per order, so the statistics and the output do not depend on --jobs).
struct Cache {
  std::map<std::tuple<size_t, size_t, size_t, size_t>, Nfp> nfps;
  std::map<std::tuple<size_t, size_t, size_t>, Region> ifps;
};

struct Candidate {
  size_t rot = 0;
  Point2 p;    // the translation p* of the rotated shape
  Point2 key;  // p* + min corner of the rotated shape's box: what rotations are compared by
  int dim = 2;
  bool boundary = false;  // chosen by the rim-contact rule
};

struct OrderRun {
  std::vector<PlacedPart> placed;
  std::vector<UnplacedPart> unplaced;
  std::vector<Bin> bins;
  bool complete = true;
  Stats stats;
  Rational placed_area = 0;
};

// F for one rotation (σ = 0: IFP + cached, translated NFPs of the relevant obstacles).
bool feasible_for(const Ctx& ctx, Cache& cache, const Bin& bin, size_t item, size_t rot, const Polygon& sheet, bool sheet_is_base,
                  Stats& st, Region& f) {
  const RotShape& rs = ctx.types[item][rot];
  ++st.feasible_calls;
  if (ctx.clearance > 0) {  // the conservative σ > 0 contract of feasible_set (docs/feasible.md §4)
    FeasibleResult fr = feasible_set(FeasibleProblem{sheet, bin.polys, rs.shape, ctx.clearance});
    if (!fr.decided) {
      ++st.undecided_candidates;
      return false;
    }
    f = std::move(fr.feasible);
    return true;
  }
  Region a;
  if (sheet_is_base && !ctx.rect[bin.container]) {
    auto key = std::make_tuple(bin.container, item, rot);
    auto it = cache.ifps.find(key);
    if (it == cache.ifps.end()) it = cache.ifps.emplace(key, ifp(sheet, rs.shape)).first;
    a = it->second;
  } else {
    a = ifp(sheet, rs.shape);
  }
  if (a.empty()) {
    f = Region{};
    return true;
  }
  const Box2 ab = region_box(a);
  std::vector<Nfp> nfps;
  for (const Obstacle& o : bin.obs) {
    // O(O, M) ⊆ int(bbox(O) ⊕ −bbox(M)): an obstacle whose box misses the IFP box is irrelevant
    const Box2 nb{{o.bb.min.x - rs.bb.max.x, o.bb.min.y - rs.bb.max.y}, {o.bb.max.x - rs.bb.min.x, o.bb.max.y - rs.bb.min.y}};
    if (!(nb.min.x < ab.max.x && ab.min.x < nb.max.x && nb.min.y < ab.max.y && ab.min.y < nb.max.y)) {
      ++st.obstacles_skipped;
      continue;
    }
    auto key = std::make_tuple(o.item, o.rot, item, rot);
    auto it = cache.nfps.find(key);
    if (it == cache.nfps.end()) {
      ++st.nfp_computed;
      it = cache.nfps.emplace(key, nfp(ctx.types[o.item][o.rot].shape, rs.shape)).first;
    } else {
      ++st.nfp_reused;
    }
    nfps.push_back(translated_nfp(it->second, o.t));
  }
  f = packoracle::detail::feasible_combine(a, nfps, true);
  return true;
}

// The sheet for one rotation: on axis rectangles clipped to the half-plane that provably holds p*
// (strip: x ≤ the free x right of every part; any rule: not beyond the best p* so far). Returns
// false when the clipped sheet cannot hold the part's box (then F ∩ half-plane = ∅).
bool clipped_sheet(const Ctx& ctx, const Bin& bin, const RotShape& rs, const std::optional<Candidate>& best, Polygon& sheet,
                   bool& is_base) {
  const Polygon& base = ctx.sheets[bin.container];
  is_base = true;
  if (!ctx.rect[bin.container]) {
    sheet = base;
    return true;
  }
  const Box2 b = bounding_box(base);
  Rational x1 = b.max.x, y1 = b.max.y;
  const Rational& s = ctx.clearance;
  const Rational w = rs.bb.max.x - rs.bb.min.x, h = rs.bb.max.y - rs.bb.min.y;
  if (ctx.kind == LayoutKind::strip) {
    // p.x = max_x + σ − bb.min.x is feasible whenever the part's height fits: every part lies in
    // x ≤ max_x (docs/nest.md §4), so p*.x ≤ that value
    const Rational xf = bin.max_x + s + w + s;
    if (xf < x1) x1 = xf;
  }
  if (best) {  // only keys ≤ the best key can win: p + bb.min ≤ key along the rule's first axis
    if (ctx.rule == Rule::xy) {
      const Rational xb = best->key.x + w + s;
      if (xb < x1) x1 = xb;
    } else {
      const Rational yb = best->key.y + h + s;
      if (yb < y1) y1 = yb;
    }
  }
  if (x1 - b.min.x < w + 2 * s || y1 - b.min.y < h + 2 * s) return false;
  is_base = x1 == b.max.x && y1 == b.max.y;
  sheet = is_base ? base : rect(b.min.x, b.min.y, x1, y1);
  return true;
}

// Every vertex of F (face vertices, edge ends, points): the verified candidates of boundary mode.
std::vector<Point2> region_vertices(const Region& f) {
  std::vector<Point2> v;
  for (const Polygon& face : f.faces) {
    v.insert(v.end(), face.outer.begin(), face.outer.end());
    for (const Ring& h : face.holes) v.insert(v.end(), h.begin(), h.end());
  }
  for (const Segment2& e : f.edges) v.push_back(e.a), v.push_back(e.b);
  v.insert(v.end(), f.points.begin(), f.points.end());
  return v;
}

// One rotation's exact feasible region in `bin` and its bottom-left point under the rule (§1.5):
// false when the rotation is pruned (`prune_against`: the best candidate so far, bottom-left only)
// or has no feasible placement. Counts rotations_pruned / rotations_tried.
bool rotation_region(const Ctx& ctx, Cache& cache, const Bin& bin, size_t item, size_t r,
                     const std::optional<Candidate>& prune_against, Stats& st, Region& f, Point2& p) {
  const RotShape& rs = ctx.types[item][r];
  Polygon sheet;
  bool is_base = true;
  if (!clipped_sheet(ctx, bin, rs, prune_against, sheet, is_base)) {
    ++st.rotations_pruned;
    return false;
  }
  ++st.rotations_tried;
  if (!feasible_for(ctx, cache, bin, item, r, sheet, is_base, st, f)) return false;
  return detail::region_lexmin(f, ctx.rule, p);
}

struct Scored {
  Candidate c;
  detail::BoundaryScore s;
};

// Boundary mode (§1.6, docs/nest.md §9): over every rotation and every vertex of its F, the largest
// score c(p) − 2|A(p) ∩ O| wins (ties: the least box corner under the rule, then the first
// rotation); it is placed if its contact passes κ·min(per(B), P), else the bottom-left candidate.
std::optional<Candidate> best_boundary(const Ctx& ctx, Cache& cache, const Bin& bin, size_t item, Stats& st) {
  const detail::Rim& rim = ctx.rims[bin.container];
  std::optional<Candidate> bl;
  std::optional<Scored> top;
  for (size_t r = 0; r < ctx.types[item].size(); ++r) {
    const RotShape& rs = ctx.types[item][r];
    Region f;
    Point2 p;
    if (!rotation_region(ctx, cache, bin, item, r, std::nullopt, st, f, p)) continue;
    const Point2 key{p.x + rs.bb.min.x, p.y + rs.bb.min.y};
    if (!bl || detail::rule_less(ctx.rule, key, bl->key)) bl = Candidate{r, p, key, detail::dimension_at(f, p)};
    for (const Point2& v : region_vertices(f)) {
      ++st.boundary_candidates;
      const Point2 vk{v.x + rs.bb.min.x, v.y + rs.bb.min.y};
      Scored sc{Candidate{r, v, vk, 2, true}, detail::boundary_score(rim, bin.occ, detail::rim_contact(rim, translated(rs.shape, v)))};
      int cmp = 1;
      if (top) {
        cmp = (sc.s.score - top->s.score).sign();
        if (cmp == 0) cmp = detail::rule_less(ctx.rule, vk, top->c.key) ? 1 : -1;  // equal keys: the earlier rotation stays
      }
      if (cmp > 0) {
        sc.c.dim = detail::dimension_at(f, v);
        top = std::move(sc);
      }
    }
  }
  if (top && detail::accepted(top->s.contact, ctx.opt.kappa, ctx.perimeters[item], ctx.rim_lengths[bin.container])) {
    ++st.boundary_placements;
    return top->c;
  }
  if (bl) ++st.boundary_fallbacks;
  return bl;
}

std::optional<Candidate> best_in_bin(const Ctx& ctx, Cache& cache, const Bin& bin, size_t item, Stats& st) {
  if (ctx.opt.mode == Mode::boundary) {
    if (!detail::rim_full(ctx.rims[bin.container], bin.occ)) return best_boundary(ctx, cache, bin, item, st);
    ++st.rim_full_skips;
  }
  std::optional<Candidate> best;
  for (size_t r = 0; r < ctx.types[item].size(); ++r) {
    const RotShape& rs = ctx.types[item][r];
    Region f;
    Point2 p;
    if (!rotation_region(ctx, cache, bin, item, r, best, st, f, p)) continue;
    // rotations are compared by the placed part's box corner p* + bb.min (frame-independent);
    // ties: the first allowed rotation in input order keeps the place (strictly less replaces)
    const Point2 key{p.x + rs.bb.min.x, p.y + rs.bb.min.y};
    if (!best || detail::rule_less(ctx.rule, key, best->key)) best = Candidate{r, p, key, detail::dimension_at(f, p)};
  }
  return best;
}

void place(const Ctx& ctx, OrderRun& run, size_t bin_index, const PartRef& part, const Candidate& c) {
  const RotShape& rs = ctx.types[part.item][c.rot];
  Bin& bin = run.bins[bin_index];
  PlacedPart pp;
  pp.item = part.item;
  pp.copy = part.copy;
  pp.rotation_deg = rs.deg;
  pp.exact_angle = rs.rr.exact;
  pp.cos_t = rs.rr.cos_t;
  pp.sin_t = rs.rr.sin_t;
  pp.translation = c.p;
  pp.container = bin_index;
  pp.dimension = c.dim;
  pp.by_boundary = c.boundary;
  pp.placed = translated(rs.shape, c.p);
  if (ctx.opt.mode == Mode::boundary) detail::occupy(bin.occ, detail::rim_contact(ctx.rims[bin.container], pp.placed));
  const Box2 bb{{rs.bb.min.x + c.p.x, rs.bb.min.y + c.p.y}, {rs.bb.max.x + c.p.x, rs.bb.max.y + c.p.y}};
  bin.obs.push_back({part.item, c.rot, c.p, pp.placed, bb});
  bin.polys.push_back(pp.placed);
  if (!bin.any || bb.max.x > bin.max_x) bin.max_x = bb.max.x;
  bin.any = true;
  run.placed_area += area(pp.placed);
  run.placed.push_back(std::move(pp));
}

Bin empty_bin(const Ctx& ctx, size_t container) {
  Bin b;
  b.container = container;
  b.max_x = bounding_box(ctx.sheets[container]).min.x;
  return b;
}

Rational used_area(const Ctx& ctx, const OrderRun& run);

OrderRun run_order(const Ctx& ctx, const std::vector<PartRef>& order, int order_index) {
  OrderRun run;
  Cache cache;
  std::vector<long> stock_used(ctx.inst.containers.size(), 0);
  std::map<std::pair<size_t, size_t>, bool> empty_fails;  // (container, item): no fit in an empty bin
  if (ctx.kind != LayoutKind::bins) run.bins.push_back(empty_bin(ctx, 0));
  const long total = static_cast<long>(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const PartRef& part = order[k];
    if (ctx.expired()) {
      run.complete = false;
      for (size_t j = k; j < order.size(); ++j) run.unplaced.push_back({order[j].item, order[j].copy, UnplacedReason::not_tried});
      break;
    }
    ++run.stats.steps;
    const long undecided_before = run.stats.undecided_candidates;
    bool done = false;
    for (size_t b = 0; b < run.bins.size() && !done; ++b)
      if (auto c = best_in_bin(ctx, cache, run.bins[b], part.item, run.stats)) place(ctx, run, b, part, *c), done = true;
    if (!done && ctx.kind == LayoutKind::bins) {
      for (size_t ci = 0; ci < ctx.inst.containers.size() && !done; ++ci) {
        const long stock = ctx.inst.containers[ci].stock;
        if (stock >= 0 && stock_used[ci] >= stock) continue;
        if (empty_fails.count({ci, part.item})) continue;
        Bin nb = empty_bin(ctx, ci);
        if (auto c = best_in_bin(ctx, cache, nb, part.item, run.stats)) {
          run.bins.push_back(std::move(nb));
          run.bins.back().container = ci;
          ++stock_used[ci];
          place(ctx, run, run.bins.size() - 1, part, *c);
          done = true;
        } else {
          empty_fails[{ci, part.item}] = true;
        }
      }
    }
    if (!done)
      run.unplaced.push_back({part.item, part.copy,
                              run.stats.undecided_candidates > undecided_before ? UnplacedReason::undecided : UnplacedReason::no_fit});
    if (ctx.opt.progress) {
      const Rational ua = used_area(ctx, run);
      ctx.opt.progress(order_index, static_cast<long>(run.placed.size()), total, ua > 0 ? Rational(run.placed_area / ua) : Rational(0));
    }
  }
  return run;
}

// The area the utilization divides by: strip = L × H, sheet = the container, bins = the used bins.
Rational strip_length_of(const Ctx& ctx, const OrderRun& run) {
  const Bin& b = run.bins[0];
  return b.any ? Rational(b.max_x + ctx.opt.margin) : Rational(0);
}
Rational used_area(const Ctx& ctx, const OrderRun& run) {
  if (ctx.kind == LayoutKind::strip) return strip_length_of(ctx, run) * ctx.strip_height;
  Rational a = 0;
  if (ctx.kind == LayoutKind::sheet) return area(ctx.inst.containers[0].shape);
  for (const Bin& b : run.bins) a += area(ctx.inst.containers[b.container].shape);
  return a;
}

std::vector<std::vector<RotShape>> prepare_types(const Layout& inst, const Options& opt) {
  std::vector<std::vector<RotShape>> types;
  for (const certify::ItemType& it : inst.items) {
    std::vector<Rational> angles = it.orientations ? *it.orientations
                                                   : std::vector<Rational>{Rational(0), Rational(90), Rational(180), Rational(270)};
    std::vector<RotShape> rots;
    for (const Rational& a : angles) {
      RotShape rs;
      rs.deg = certify::reduce_degrees(a);
      rs.rr = rational_rotation(rs.deg, opt.angle_bits);
      rs.shape = rs.rr.exact ? rotated_quarter_turns(it.shape, rs.rr.quarter_turns) : rotated(it.shape, rs.rr.cos_t, rs.rr.sin_t);
      rs.bb = bounding_box(rs.shape);
      rots.push_back(std::move(rs));
    }
    types.push_back(std::move(rots));
  }
  return types;
}

// Containers given to F, whose clearance σ also applies to the sheet boundary: an axis rectangle is
// offset outward by σ − m (exact: B+p keeps distance ≥ σ from the boundary of the rectangle grown by
// σ − m iff it lies in the rectangle shrunk by m); another sheet keeps clearance max(σ, m) to its
// boundary and between parts (conservative, docs/nest.md §5).
void prepare_sheets(Ctx& ctx) {
  const Rational& s = ctx.opt.spacing;
  const Rational& m = ctx.opt.margin;
  ctx.clearance = s;
  std::vector<Polygon> shapes;
  if (ctx.kind == LayoutKind::strip) {
    // the strip [0, ∞) × [0, H]: clipped_sheet sets x1 per step, so the base length must not bind;
    // Σ of every copy's largest box side (+ clearances) bounds every layout's length
    Rational len = 1 + 2 * (s + m);
    for (size_t i = 0; i < ctx.inst.items.size(); ++i) {
      Rational mx = 0;
      for (const RotShape& rs : ctx.types[i]) mx = std::max(mx, std::max(Rational(rs.bb.max.x - rs.bb.min.x), Rational(rs.bb.max.y - rs.bb.min.y)));
      len += (mx + 2 * s) * ctx.inst.items[i].demand;
    }
    shapes.push_back(rect(0, 0, len, ctx.strip_height));
  } else {
    for (const certify::Container& c : ctx.inst.containers) shapes.push_back(c.shape);
  }
  for (Polygon& sh : shapes) {
    const bool r = is_axis_rect(sh);
    if (r && m != s) {
      const Box2 b = bounding_box(sh);
      const Rational d = m - s;  // shrink by d (grow when d < 0)
      if (b.max.x - b.min.x <= 2 * d || b.max.y - b.min.y <= 2 * d)
        throw Error(ErrorCode::invalid_argument, "nest: the margin leaves no room in the container");
      sh = rect(b.min.x + d, b.min.y + d, b.max.x - d, b.max.y - d);
    } else if (!r && m > s) {
      ctx.clearance = m;
    }
    ctx.sheets.push_back(sh);
    ctx.rect.push_back(r);
  }
  if (ctx.opt.mode != Mode::boundary) return;
  // the rim: the boundary of the region the parts must lie in (an axis rectangle shrunk by m; another
  // sheet as given, touched only when max(σ, m) = 0)
  for (const certify::Container& c : ctx.inst.containers) {
    Polygon region = c.shape;
    if (is_axis_rect(region) && m > 0) {
      const Box2 b = bounding_box(region);
      region = rect(b.min.x + m, b.min.y + m, b.max.x - m, b.max.y - m);
    }
    ctx.rims.push_back(detail::make_rim(region, ctx.opt.tolerance.value_or(0)));
    ctx.rim_lengths.push_back(detail::rim_length(ctx.rims.back()));
  }
  for (const certify::ItemType& it : ctx.inst.items) ctx.perimeters.push_back(detail::perimeter(it.shape));
}

// The densest layout wins (§1.5 multi-start): density / utilization, ties by order index.
bool better(const Ctx& ctx, const OrderRun& a, const OrderRun& b) {
  const Rational ua = used_area(ctx, a), ub = used_area(ctx, b);
  const Rational da = ua > 0 ? Rational(a.placed_area / ua) : Rational(0), db = ub > 0 ? Rational(b.placed_area / ub) : Rational(0);
  if (a.placed.size() != b.placed.size() && ctx.kind != LayoutKind::sheet) return a.placed.size() > b.placed.size();
  return da > db;
}

// The layout certify checks: every item type with demand = the copies placed (docs/nest.md §5);
// non-quarter placements carry their exact placed polygon.
Layout certified_layout(const Ctx& ctx, const OrderRun& run, std::vector<size_t>& bins) {
  Layout L;
  L.name = ctx.inst.name;
  L.format = "packoracle";
  L.kind = ctx.kind;
  L.items = ctx.inst.items;
  for (certify::ItemType& t : L.items) t.demand = 0;
  if (ctx.kind == LayoutKind::strip) {
    Rational len = strip_length_of(ctx, run);
    if (len == 0) len = 1;  // nothing placed: any positive length certifies the empty layout
    L.strip_width = len;
    L.strip_height = ctx.strip_height;
    certify::Container c;
    c.id = "strip";
    c.shape = rect(0, 0, len, ctx.strip_height);
    c.is_rectangle = true;
    L.containers.push_back(c);
  } else {
    for (const Bin& b : run.bins) {
      L.containers.push_back(ctx.inst.containers[b.container]);
      bins.push_back(b.container);
    }
  }
  for (const PlacedPart& p : run.placed) {
    certify::Placement pl;
    pl.item = p.item;
    pl.rotation_deg = p.rotation_deg;
    pl.translation = p.translation;
    pl.container = p.container;
    if (!p.exact_angle) pl.placed = p.placed;
    L.placements.push_back(pl);
    ++L.items[p.item].demand;
  }
  return L;
}

}  // namespace

NestResult nest(const Layout& inst, const Options& options) {
  if (options.orders < 1) throw Error(ErrorCode::invalid_argument, "nest: --orders must be >= 1");
  if (options.spacing < 0 || options.margin < 0) throw Error(ErrorCode::invalid_argument, "nest: --spacing and --margin must be >= 0");
  if (options.angle_bits < 4 || options.angle_bits > 200) throw Error(ErrorCode::invalid_argument, "nest: angle bits must be in [4, 200]");
  if (inst.containers.empty()) throw Error(ErrorCode::invalid_argument, "nest: the instance has no container");
  for (const certify::ItemType& t : inst.items)
    if (t.min_quality) throw Error(ErrorCode::invalid_argument, "nest: quality zones (min_quality) are not supported");
  Ctx ctx{inst, options, Rule::yx, LayoutKind::sheet, {}, {}, {}, 0, 0, {}, {}, {}, {}, false};
  ctx.kind = inst.kind;
  if (ctx.kind == LayoutKind::sheet && inst.containers.size() != 1) throw Error(ErrorCode::invalid_argument, "nest: a sheet instance has one container");
  if (ctx.kind == LayoutKind::strip) {
    if (!inst.strip_height) throw Error(ErrorCode::invalid_argument, "nest: a strip instance needs a strip height");
    ctx.strip_height = *inst.strip_height;
  }
  if (options.mode == Mode::boundary && ctx.kind == LayoutKind::strip)
    throw Error(ErrorCode::invalid_argument, "nest: boundary mode needs a sheet or bins (a strip has no closed rim)");
  if (options.kappa < 0) throw Error(ErrorCode::invalid_argument, "nest: --kappa must be >= 0");
  if (options.tolerance && options.mode != Mode::boundary)
    throw Error(ErrorCode::invalid_argument, "nest: --tolerance applies to --mode boundary only");
  if (options.tolerance && *options.tolerance < 0) throw Error(ErrorCode::invalid_argument, "nest: --tolerance must be >= 0");
  ctx.rule = options.rule ? *options.rule : ctx.kind == LayoutKind::strip ? Rule::xy : Rule::yx;
  ctx.types = prepare_types(inst, options);
  prepare_sheets(ctx);
  if (options.time_limit > 0) {
    ctx.has_deadline = true;
    ctx.deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(static_cast<long long>(options.time_limit * 1e6));
  }

  // the K orders (§1.5) and their runs, in parallel over --jobs; results are kept by index
  const int K = options.orders;
  std::vector<OrderSummary> summaries(K);
  std::vector<std::vector<PartRef>> orders(K);
  for (int k = 0; k < K; ++k) {
    summaries[k].index = k;
    summaries[k].kind = k < 4 ? static_cast<OrderKind>(k) : OrderKind::shuffle;
    if (k >= 4) summaries[k].seed = options.seed + static_cast<unsigned long long>(k - 4);
    orders[k] = detail::make_order(inst, summaries[k].kind, summaries[k].seed.value_or(0));
  }
  std::vector<std::optional<OrderRun>> runs(K);
  std::atomic<int> next{0};
  std::mutex err_mu;
  std::optional<Error> first_error;
  int first_error_index = K;
  auto worker = [&] {
    for (int k; (k = next++) < K;) {
      try {
        if (k > 0 && ctx.expired()) continue;  // never started: the budget is spent
        runs[k] = run_order(ctx, orders[k], k);
      } catch (const Error& e) {
        std::lock_guard<std::mutex> g(err_mu);
        if (k < first_error_index) first_error = e, first_error_index = k;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(err_mu);
        if (k < first_error_index) first_error = Error(ErrorCode::internal, e.what()), first_error_index = k;
      }
    }
  };
  const int nthreads = std::max(1, std::min(options.jobs, K));
  run_worker_threads(nthreads, worker);
  if (first_error) throw *first_error;

  int chosen = -1;
  bool any_complete = false;
  for (int k = 0; k < K; ++k) any_complete = any_complete || (runs[k] && runs[k]->complete);
  for (int k = 0; k < K; ++k) {
    if (!runs[k]) continue;
    OrderSummary& s = summaries[k];
    s.complete = runs[k]->complete;
    s.placed = static_cast<long>(runs[k]->placed.size());
    s.placed_area = runs[k]->placed_area;
    if (ctx.kind == LayoutKind::strip) s.strip_length = strip_length_of(ctx, *runs[k]);
    s.bins_used = ctx.kind == LayoutKind::bins ? static_cast<long>(runs[k]->bins.size()) : 1;
    if (any_complete && !runs[k]->complete) continue;
    if (chosen < 0 || better(ctx, *runs[k], *runs[chosen])) chosen = k;
  }
  NestResult res;
  res.kind = ctx.kind;
  res.rule = ctx.rule;
  res.options = options;
  res.options.progress = nullptr;
  res.orders = summaries;
  res.budget_exhausted = ctx.has_deadline && std::any_of(runs.begin(), runs.end(), [](const auto& r) { return !r || !r->complete; });
  OrderRun& run = *runs[chosen];
  res.chosen_order = chosen;
  res.complete = run.complete;
  res.placements = run.placed;
  res.unplaced = run.unplaced;
  res.stats = run.stats;
  res.placed_area = run.placed_area;
  res.container_area = used_area(ctx, run);
  res.utilization = res.container_area > 0 ? Rational(res.placed_area / res.container_area) : Rational(0);
  if (ctx.kind == LayoutKind::strip) {
    res.strip_length = strip_length_of(ctx, run);
    res.strip_height = ctx.strip_height;
    res.density = res.utilization;
  }
  for (const PlacedPart& p : res.placements)
    for (const RotShape& rs : ctx.types[p.item])
      if (rs.deg == p.rotation_deg && !rs.rr.exact) res.max_angle_error_bound = std::max(res.max_angle_error_bound, rs.rr.error_bound);
  res.layout = certified_layout(ctx, run, res.bins);
  certify::Options co;
  co.spacing = options.spacing;
  co.margin = options.margin;
  res.report = certify::certify(res.layout, co);
  if (res.report.verdict != certify::Verdict::feasible)
    throw Error(ErrorCode::internal, std::string("nest: the layout does not certify feasible (") + certify::to_string(res.report.verdict) + ")");
  // the certificate's exact figures must equal the nester's own (placed area is computed twice)
  if (res.report.metrics.placed_area != res.placed_area) throw Error(ErrorCode::internal, "nest: placed area differs from the certificate");
  return res;
}

}  // namespace packoracle::nest
