// `stability`: the exact rigid-block equilibrium LP of a pile (issue #10, §2.7; docs/stability.md).
// Unknowns: weights λ ≥ 0 of the rational generators of a friction pyramid at every contact point.
// Equations: force and torque (about the exact COM) balance of every free stone under gravity.
// Inscribed pyramids: a feasible LP proves the pile can stand; circumscribed: an infeasible LP proves
// it cannot. Every certificate is re-verified here in exact rationals.
#include "packoracle/stability3d.hpp"

#include <gmpxx.h>

#include <cmath>
#include <map>

#include "packoracle/mesh_check.hpp"
#include "packoracle/predicates.hpp"
#include "src/pack3d/contact3d.hpp"
#include "src/pack3d/lp_qsopt.hpp"
#include "src/pack3d/stability_lp.hpp"

namespace packoracle {

const char* to_string(StabilityVerdict v) {
  switch (v) {
    case StabilityVerdict::admissible: return "admissible";
    case StabilityVerdict::not_admissible: return "not_admissible";
    case StabilityVerdict::undecided: return "undecided";
  }
  return "?";
}

namespace {

using detail3d::cross;
using detail3d::dot;
using detail3d::sub;

Point3 scale(const Point3& a, const Rational& s) { return {a.x * s, a.y * s, a.z * s}; }
Point3 add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// Rational r with r² ≤ q (lower) or r² ≥ q (upper), exact when q is a rational square; q ≥ 0.
Rational sqrt_bound(const Rational& q, bool upper) {
  if (sgn(q) == 0) return 0;
  if (mpz_perfect_square_p(q.get_num_mpz_t()) && mpz_perfect_square_p(q.get_den_mpz_t())) {
    mpz_class n, d;
    mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
    mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
    Rational r(n, d);
    r.canonicalize();
    return r;
  }
  const double s = std::sqrt(to_double(q));
  const double scale2 = std::ldexp(1.0, 40 - std::ilogb(s > 0 ? s : 1.0));
  Rational r(mpz_class(upper ? std::ceil(s * scale2) : std::floor(s * scale2)), mpz_class(1));
  r /= Rational(scale2);
  Rational step = r / 1000000 + Rational(1, 1000000000);
  while (upper ? r * r < q : r * r > q) r += upper ? step : -step;
  if (!upper && sgn(r) < 0) r = 0;
  return r;
}

// k rational points on the unit circle, CCW, with (1, 0) first and (−1, 0) at k/2.
std::vector<Point2> circle_points(unsigned k) {
  std::vector<Point2> out;
  const double pi = std::acos(-1.0);
  for (unsigned j = 0; j < k; ++j) {
    if (2 * j == k) {
      out.push_back({-1, 0});
      continue;
    }
    const double th = 2 * pi * j / k;
    Rational t(mpz_class(static_cast<long>(std::llround(std::tan(th / 2) * 1048576.0))), mpz_class(1048576));
    t.canonicalize();  // gmpxx's (num, den) constructor does not: non-canonical data broke == and QSopt_ex
    const Rational d = 1 + t * t;
    out.push_back({(1 - t * t) / d, 2 * t / d});
  }
  return out;
}

struct Pyramid {
  std::vector<Point3> gens;  // generators n + u_j (into stone a)
  Rational ratio;            // inscribed: min edge distance²/R²; circumscribed: max |u|²/R²
};

// Inscribed / circumscribed pyramid about the Coulomb cone of friction mu around n (proofs in
// docs/stability.md §pyramids); every claim is checked exactly (throws internal if one fails).
Pyramid pyramid(const Point3& n, const Rational& mu, const std::vector<Point2>& P, bool circumscribed) {
  const Rational N = dot(n, n), R2 = mu * mu * N;
  if (sgn(R2) == 0) return Pyramid{{n}, 1};  // μ = 0: the normal ray alone is the cone
  const Rational ax = abs(n.x), ay = abs(n.y), az = abs(n.z);
  const Point3 axis = (ax <= ay && ax <= az) ? Point3{1, 0, 0} : (ay <= az ? Point3{0, 1, 0} : Point3{0, 0, 1});
  const Point3 e1 = cross(n, axis), e2 = cross(n, e1);
  const Rational E1 = dot(e1, e1), E2 = dot(e2, e2);
  const Rational a = sqrt_bound(R2 / E1, circumscribed), b = sqrt_bound(R2 / E2, circumscribed);
  const std::size_t k = P.size();
  std::vector<Point2> V;  // polygon in (e1, e2) coefficients
  for (std::size_t j = 0; j < k; ++j) {
    Point2 q = P[j];
    if (circumscribed) {  // intersection of the tangents at P_j and P_{j+1}
      const Point2& r = P[(j + 1) % k];
      const Rational d = 1 + q.x * r.x + q.y * r.y;
      q = {(q.x + r.x) / d, (q.y + r.y) / d};
    }
    V.push_back({a * q.x, b * q.y});
  }
  Pyramid py;
  bool first = true;
  for (std::size_t j = 0; j < k; ++j) {
    const Point3 u = add(scale(e1, V[j].x), scale(e2, V[j].y));
    py.gens.push_back(add(n, u));
    const Rational uu = dot(u, u);
    if (!circumscribed && uu > R2) throw Error(ErrorCode::internal, "inscribed pyramid generator outside the cone");
    if (circumscribed && sgn(R2) > 0) {
      const Rational r = uu / R2;
      if (first || r > py.ratio) py.ratio = r;
    }
    // Edge V_j V_{j+1}: squared distance from the centre, in the metric diag(E1, E2).
    const Point2& p = V[j];
    const Point2& q = V[(j + 1) % k];
    const Rational cr = p.x * q.y - p.y * q.x;
    const Rational len2 = (q.x - p.x) * (q.x - p.x) * E1 + (q.y - p.y) * (q.y - p.y) * E2;
    const Rational dist2 = cr * cr * E1 * E2 / len2;
    if (circumscribed && (sgn(cr) <= 0 || dist2 < R2)) throw Error(ErrorCode::internal, "circumscribed pyramid misses the cone");
    if (!circumscribed && sgn(R2) > 0) {
      const Rational r = dist2 / R2;
      if (first || r < py.ratio) py.ratio = r;
    }
    first = false;
  }
  return py;
}

struct Column {
  std::size_t contact, point;
  Point3 g;
};

struct System {
  std::size_t rows = 0;
  std::vector<Column> cols;
  std::vector<detail3d::SparseEntry> entries;
  std::vector<Rational> b;
};

// Rows 6k..6k+5 for row_stones[k] (row_of[stone] = 6k, −1 for a stone held fixed); columns: the
// generators at every contact point of a contact with at least one stone that has rows.
System build_system(const StabilityReport& rep, const std::vector<std::size_t>& row_stones, const std::vector<long>& row_of,
                    const std::vector<Pyramid>& pyr) {
  System s;
  s.rows = 6 * row_stones.size();
  s.b.assign(s.rows, 0);
  for (std::size_t k = 0; k < row_stones.size(); ++k) s.b[6 * k + 2] = rep.stones[row_stones[k]].mass;
  for (std::size_t c = 0; c < rep.contacts.size(); ++c) {
    const Contact& ct = rep.contacts[c];
    const long ra = row_of[ct.a];
    const long rb = ct.other == ContactOther::stone ? row_of[ct.b] : -1;
    if (ra < 0 && rb < 0) continue;
    for (std::size_t p = 0; p < ct.points.size(); ++p)
      for (const Point3& g : pyr[c].gens) {
        const std::size_t col = s.cols.size();
        s.cols.push_back({c, p, g});
        auto put = [&](long r0, const Point3& f, const Point3& com) {
          const Point3 t = cross(sub(ct.points[p], com), f);
          const Rational* v[6] = {&f.x, &f.y, &f.z, &t.x, &t.y, &t.z};
          for (int i = 0; i < 6; ++i)
            if (sgn(*v[i]) != 0) s.entries.push_back({static_cast<std::size_t>(r0) + i, col, *v[i]});
        };
        if (ra >= 0) put(ra, g, rep.stones[ct.a].com);
        if (rb >= 0) put(rb, Point3{-g.x, -g.y, -g.z}, rep.stones[ct.b].com);
      }
  }
  return s;
}

// Exact re-checks (never trust the solver).
bool verify_feasible(const System& s, const std::vector<Rational>& x) {
  if (x.size() != s.cols.size()) return false;
  for (const Rational& v : x)
    if (sgn(v) < 0) return false;
  std::vector<Rational> ax(s.rows, 0);
  for (const auto& e : s.entries) ax[e.row] += e.value * x[e.col];
  return ax == s.b;
}
bool verify_farkas(const System& s, const std::vector<Rational>& y) {
  if (y.size() != s.rows) return false;
  std::vector<Rational> aty(s.cols.size(), 0);
  for (const auto& e : s.entries) aty[e.col] += e.value * y[e.row];
  for (const Rational& v : aty)
    if (sgn(v) > 0) return false;
  Rational by = 0;
  for (std::size_t r = 0; r < s.rows; ++r) by += s.b[r] * y[r];
  return sgn(by) > 0;
}

PyramidLp solve(const System& s, double limit, std::string& note) {
  PyramidLp out;
  const detail3d::FeasibilityResult r = detail3d::lp_feasibility(s.rows, s.cols.size(), s.entries, s.b, limit);
  out.seconds = r.seconds;
  out.objective = r.objective;
  if (r.status == detail3d::FeasibilityResult::Status::limit) {
    // QSopt_ex may reject a basis it solved exactly (status 6): its candidates still decide the LP
    // when they pass the exact checks (a verified λ or Farkas y is a proof, whoever found it).
    if (verify_feasible(s, r.x)) {
      out.solved = out.feasible = out.verified = true, out.lambda = r.x;
    } else if (verify_farkas(s, r.y)) {
      out.solved = out.verified = true, out.farkas = r.y;
    } else if (note.empty()) {
      note = r.note.empty() ? "LP time limit reached" : r.note;
    }
    return out;
  }
  out.solved = true;
  out.feasible = r.status == detail3d::FeasibilityResult::Status::feasible;
  if (out.feasible) out.lambda = r.x, out.verified = verify_feasible(s, r.x);
  else out.farkas = r.y, out.verified = verify_farkas(s, r.y);
  return out;
}

void com_gate(StoneBalance& sb, std::size_t i, const std::vector<Contact>& contacts) {
  std::vector<Point2> pts;
  for (const Contact& c : contacts) {
    if (!c.normal_known) continue;
    const bool mine = c.a == i, theirs = c.other == ContactOther::stone && c.b == i;
    if (!mine && !theirs) continue;
    const int nz = sgn(c.normal.z) * (mine ? 1 : -1);
    if (nz <= 0) continue;
    for (const Point3& p : c.points) pts.push_back({p.x, p.y});
  }
  sb.support_points = pts.size();
  sb.support_hull = convex_hull(pts);
  const Point2 c{sb.com.x, sb.com.y};
  const Ring& h = sb.support_hull;
  if (h.empty()) return;
  if (h.size() == 1) {
    sb.com_over_support = h[0] == c;
    if (!sb.com_over_support) sb.witness_edge = std::make_pair(h[0], h[0]);
    return;
  }
  if (h.size() == 2) {
    sb.com_over_support = on_segment(c, h[0], h[1]);
    if (!sb.com_over_support) sb.witness_edge = std::make_pair(h[0], h[1]);
    return;
  }
  sb.com_over_support = true;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const Point2 &p = h[k], &q = h[(k + 1) % h.size()];
    if (sgn(Rational((q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x))) < 0) {
      sb.com_over_support = false;
      sb.witness_edge = std::make_pair(p, q);
      return;
    }
  }
}

std::vector<LocalForce> local_forces(const StabilityReport& rep, std::size_t i, const System& si, const std::vector<Rational>& lambda);

// The local LP of free stone i (every other stone held fixed; docs/stability.md §per-stone).
StoneVerdict local_verdict(const StabilityReport& rep, std::size_t i, const std::vector<Pyramid>& in,
                           const std::vector<Pyramid>& out, double limit) {
  StoneVerdict v;
  for (const Contact& c : rep.contacts)
    if ((c.a == i || (c.other == ContactOther::stone && c.b == i)) && !c.normal_known) {
      v.reason = "a contact has no supporting plane (vertex/edge configuration)";
      return v;
    }
  std::vector<long> row_of(rep.stones.size(), -1);
  row_of[i] = 0;
  const System si = build_system(rep, {i}, row_of, in);
  v.columns = si.cols.size();
  if (si.cols.empty()) {  // no contact: y = b (Aᵀy is empty, bᵀy = m² > 0)
    if (!verify_farkas(si, si.b)) throw Error(ErrorCode::internal, "no-contact Farkas vector failed the exact check");
    v.verdict = StabilityVerdict::not_admissible, v.farkas = si.b;
    return v;
  }
  std::string note;
  const PyramidLp a = solve(si, limit, note);
  if (a.solved && a.feasible && a.verified) {
    v.verdict = StabilityVerdict::admissible, v.forces = local_forces(rep, i, si, a.lambda);
    return v;
  }
  const System so = build_system(rep, {i}, row_of, out);
  const PyramidLp b = solve(so, limit, note);
  if (b.solved && !b.feasible && b.verified) {
    v.verdict = StabilityVerdict::not_admissible, v.farkas = b.farkas;
    return v;
  }
  if ((a.solved && a.feasible) || (b.solved && !b.feasible)) v.reason = "the solver's certificate failed the exact check";
  else if (!a.solved || !b.solved) v.reason = note.empty() ? "LP limit" : note;
  else v.reason = "feasible with the circumscribed pyramids, infeasible with the inscribed ones (see friction bracket)";
  return v;
}

// Local forces on stone i from a verified λ of its local system.
std::vector<LocalForce> local_forces(const StabilityReport& rep, std::size_t i, const System& si, const std::vector<Rational>& lambda) {
  std::map<std::pair<std::size_t, std::size_t>, Point3> sum;
  for (std::size_t j = 0; j < si.cols.size(); ++j) {
    if (sgn(lambda[j]) == 0) continue;
    const Column& col = si.cols[j];
    const Point3 f = scale(col.g, rep.contacts[col.contact].a == i ? lambda[j] : Rational(-lambda[j]));
    auto it = sum.emplace(std::make_pair(col.contact, col.point), Point3{0, 0, 0}).first;
    it->second = add(it->second, f);
  }
  std::vector<LocalForce> out;
  for (const auto& [cp, f] : sum) out.push_back({cp.first, cp.second, f});
  return out;
}

// All local LPs of one pyramid kind as ONE block-diagonal LP (one solver process instead of one per
// stone). The slack rewrite separates by block, so its optimum restricted to a block is optimal for
// that block; each block's λ / y is re-verified exactly on its own system, and a block whose check
// fails falls back to its own LP (local_verdict).
struct Batch {
  std::vector<std::vector<Rational>> x, y;  // per block, possibly empty
};
Batch solve_blocks(const std::vector<System>& blocks, double limit) {
  std::size_t rows = 0, cols = 0;
  std::vector<detail3d::SparseEntry> entries;
  std::vector<Rational> b;
  for (const System& s : blocks) {
    for (const auto& e : s.entries) entries.push_back({e.row + rows, e.col + cols, e.value});
    b.insert(b.end(), s.b.begin(), s.b.end());
    rows += s.rows, cols += s.cols.size();
  }
  const detail3d::FeasibilityResult r = detail3d::lp_feasibility(rows, cols, entries, b, limit);
  Batch out;
  std::size_t r0 = 0, c0 = 0;
  for (const System& s : blocks) {
    out.x.emplace_back(), out.y.emplace_back();
    if (r.x.size() == cols) out.x.back().assign(r.x.begin() + c0, r.x.begin() + c0 + s.cols.size());
    if (r.y.size() == rows) out.y.back().assign(r.y.begin() + r0, r.y.begin() + r0 + s.rows);
    r0 += s.rows, c0 += s.cols.size();
  }
  return out;
}

// Per-stone verdicts of the free stones; an admissible pile certifies every stone with its forces.
void stone_verdicts(StabilityReport& rep, const std::vector<Pyramid>& in, const std::vector<Pyramid>& out, double limit) {
  rep.stone_verdicts.assign(rep.free_stones.size(), StoneVerdict{});
  if (rep.verdict == StabilityVerdict::admissible) {
    for (StoneVerdict& v : rep.stone_verdicts) v.verdict = StabilityVerdict::admissible, v.from_pile = true;
    return;
  }
  // Stones with a normal-less contact or no contact are decided by local_verdict alone (no LP).
  std::vector<std::size_t> batch;  // indices k into free_stones
  std::vector<System> sin, sout;
  for (std::size_t k = 0; k < rep.free_stones.size(); ++k) {
    const std::size_t i = rep.free_stones[k];
    std::vector<long> row_of(rep.stones.size(), -1);
    row_of[i] = 0;
    bool normals = true;
    for (const Contact& c : rep.contacts)
      if ((c.a == i || (c.other == ContactOther::stone && c.b == i)) && !c.normal_known) normals = false;
    System s = build_system(rep, {i}, row_of, in);
    if (!normals || s.cols.empty()) {
      rep.stone_verdicts[k] = local_verdict(rep, i, in, out, limit);
      continue;
    }
    batch.push_back(k);
    sin.push_back(std::move(s));
    sout.push_back(build_system(rep, {i}, row_of, out));
  }
  std::vector<char> done(batch.size(), 0), in_farkas(batch.size(), 0);
  if (!batch.empty()) {
    const Batch bi = solve_blocks(sin, limit);
    for (std::size_t q = 0; q < batch.size(); ++q) {
      StoneVerdict& v = rep.stone_verdicts[batch[q]];
      v.columns = sin[q].cols.size();
      if (verify_feasible(sin[q], bi.x[q])) {
        v.verdict = StabilityVerdict::admissible, v.forces = local_forces(rep, rep.free_stones[batch[q]], sin[q], bi.x[q]);
        done[q] = 1;
      } else {
        in_farkas[q] = verify_farkas(sin[q], bi.y[q]);
      }
    }
    std::vector<std::size_t> rest;
    std::vector<System> srest;
    for (std::size_t q = 0; q < batch.size(); ++q)
      if (!done[q]) rest.push_back(q), srest.push_back(sout[q]);
    if (!rest.empty()) {
      const Batch bo = solve_blocks(srest, limit);
      for (std::size_t t = 0; t < rest.size(); ++t) {
        const std::size_t q = rest[t];
        StoneVerdict& v = rep.stone_verdicts[batch[q]];
        if (verify_farkas(sout[q], bo.y[t])) {
          v.verdict = StabilityVerdict::not_admissible, v.farkas = bo.y[t];
          done[q] = 1;
        } else if (in_farkas[q] && verify_feasible(sout[q], bo.x[t])) {
          v.reason = "feasible with the circumscribed pyramids, infeasible with the inscribed ones (see friction bracket)";
          done[q] = 1;
        }
      }
    }
    for (std::size_t q = 0; q < batch.size(); ++q)  // a block the batch did not settle: its own LP
      if (!done[q]) rep.stone_verdicts[batch[q]] = local_verdict(rep, rep.free_stones[batch[q]], in, out, limit);
  }
  if (rep.verdict == StabilityVerdict::not_admissible)
    for (std::size_t k = 0; k < rep.free_stones.size(); ++k)
      for (int r = 0; r < 6; ++r)
        if (sgn(rep.circumscribed.farkas[6 * k + r]) != 0) {
          rep.farkas_stones.push_back(rep.free_stones[k]);
          break;
        }
}

}  // namespace

StabilityReport stability(const Scene& scene, const StabilityOptions& opt) {
  if (sgn(opt.friction) < 0) throw Error(ErrorCode::invalid_argument, "--friction must be >= 0");
  if (sgn(opt.density) <= 0) throw Error(ErrorCode::invalid_argument, "--density must be > 0");
  if (opt.facets < 4 || opt.facets % 2 || opt.facets > 64) throw Error(ErrorCode::invalid_argument, "--facets must be even, 4..64");
  const std::size_t n = scene.stones.size();
  StabilityReport rep;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshReport r = check_mesh(scene.meshes[m]);
    if (!r.valid) throw Error(r.error->code(), "stone mesh '" + scene.mesh_paths[m] + "': " + r.error->message());
  }
  std::map<std::string, std::size_t> by_id;
  for (std::size_t i = 0; i < n; ++i) by_id[scene.stones[i].id] = i;
  rep.stones.resize(n);
  for (const std::string& f : opt.fixed) {
    auto it = by_id.find(f);
    if (it == by_id.end()) throw Error(ErrorCode::invalid_argument, "--fixed: no stone with id '" + f + "'");
    rep.stones[it->second].fixed = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    StoneBalance& sb = rep.stones[i];
    sb.id = scene.stones[i].id;
    sb.mass = mesh_volume(scene.stones[i].placed) * opt.density;
    sb.com = center_of_mass(scene.stones[i].placed);
  }
  rep.contacts = scene_contacts(scene);
  std::vector<long> row_of(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (!rep.stones[i].fixed) row_of[i] = static_cast<long>(6 * rep.free_stones.size()), rep.free_stones.push_back(i);
  for (std::size_t i : rep.free_stones) com_gate(rep.stones[i], i, rep.contacts);
  const std::vector<Point2> P = circle_points(opt.facets);
  std::vector<Pyramid> in, out;
  for (const Contact& c : rep.contacts) {
    in.push_back(pyramid(c.normal_known ? c.normal : Point3{0, 0, 1}, opt.friction, P, false));
    out.push_back(pyramid(c.normal_known ? c.normal : Point3{0, 0, 1}, opt.friction, P, true));
  }
  for (const Contact& c : rep.contacts) {
    const bool free_involved = row_of[c.a] >= 0 || (c.other == ContactOther::stone && row_of[c.b] >= 0);
    if (!c.normal_known && free_involved) {
      rep.reason = "a contact of stone '" + scene.stones[c.a].id + "' has no supporting plane (vertex/edge configuration)";
      stone_verdicts(rep, in, out, opt.time_limit_seconds);
      return rep;
    }
  }
  if (rep.free_stones.empty()) {
    rep.verdict = StabilityVerdict::admissible;
    rep.reason = "no free stone";
    return rep;
  }
  for (std::size_t c = 0; c < rep.contacts.size(); ++c) {
    const Rational mi = opt.friction * opt.friction * in[c].ratio, mo = opt.friction * opt.friction * out[c].ratio;
    if (c == 0 || mi < rep.mu_in_sq) rep.mu_in_sq = mi;
    if (c == 0 || mo > rep.mu_out_sq) rep.mu_out_sq = mo;
  }
  const System si = build_system(rep, rep.free_stones, row_of, in);
  rep.rows = si.rows, rep.columns = si.cols.size();
  std::string note;  // why an LP gave no answer (time limit, solver process died)
  rep.inscribed = solve(si, opt.time_limit_seconds, note);
  if (rep.inscribed.solved && rep.inscribed.feasible) {
    if (!rep.inscribed.verified) throw Error(ErrorCode::internal, "QSopt_ex's force vector failed the exact check");
    rep.verdict = StabilityVerdict::admissible;
    rep.forces.resize(rep.contacts.size());
    for (std::size_t c = 0; c < rep.contacts.size(); ++c) rep.forces[c].assign(rep.contacts[c].points.size(), Point3{0, 0, 0});
    for (std::size_t j = 0; j < si.cols.size(); ++j)
      if (sgn(rep.inscribed.lambda[j]) != 0) {
        Point3& f = rep.forces[si.cols[j].contact][si.cols[j].point];
        f = add(f, scale(si.cols[j].g, rep.inscribed.lambda[j]));
      }
    stone_verdicts(rep, in, out, opt.time_limit_seconds);
    return rep;
  }
  const System so = build_system(rep, rep.free_stones, row_of, out);
  rep.circumscribed = solve(so, opt.time_limit_seconds, note);
  if (rep.circumscribed.solved && !rep.circumscribed.feasible) {
    if (!rep.circumscribed.verified) throw Error(ErrorCode::internal, "QSopt_ex's Farkas vector failed the exact check");
    rep.verdict = StabilityVerdict::not_admissible;
    stone_verdicts(rep, in, out, opt.time_limit_seconds);
    return rep;
  }
  if (!rep.inscribed.solved || !rep.circumscribed.solved) rep.reason = note;
  else rep.reason = "feasible with the circumscribed pyramids, infeasible with the inscribed ones (see friction bracket)";
  stone_verdicts(rep, in, out, opt.time_limit_seconds);
  return rep;
}

detail3d::EquilibriumLp detail3d::equilibrium_lp(const StabilityReport& rep, const StabilityOptions& opt, bool circumscribed,
                                                 std::optional<std::size_t> stone) {
  const std::vector<Point2> P = circle_points(opt.facets);
  std::vector<Pyramid> pyr;
  for (const Contact& c : rep.contacts) pyr.push_back(pyramid(c.normal_known ? c.normal : Point3{0, 0, 1}, opt.friction, P, circumscribed));
  std::vector<long> row_of(rep.stones.size(), -1);
  std::vector<std::size_t> rows = stone ? std::vector<std::size_t>{*stone} : rep.free_stones;
  for (std::size_t k = 0; k < rows.size(); ++k) row_of[rows[k]] = static_cast<long>(6 * k);
  System s = build_system(rep, rows, row_of, pyr);
  return {s.rows, s.cols.size(), std::move(s.entries), std::move(s.b)};
}

}  // namespace packoracle
