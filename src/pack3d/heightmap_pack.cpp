// pack3d heightmap (issue #11 §2.1): the seed's per-column interval heightmap packer, exactly.
// Per stone and orientation o: the profiles B°(m), T°(m) over the closed footprint cells (exact:
// exact_column_profile; --sampled: sampled_column_profile, both in src/geom3d/heightmap.cpp); per
// anchor a the lowest z whose slabs [z + B°(m), z + T°(m)] meet no stored interval's interior (voids
// under overhangs are reused; without voids this is the rest height max_m [H(a+m) − B°(m)]); the
// container fit; the score S(a,o) = w_h Σ_m max(0, z + T°(m) − H(a+m)) + w_c (a_x + a_y); the least
// score wins, ties by a seeded hash of (stone, o, a); then the H / interval updates.
// Why exact profiles never interpenetrate: a point p interior to two stones lies in a closed cell m of
// both footprints, and a vertical segment through p inside each stone gives B(m) < p_z < T(m) for
// both, so their open slabs in m overlap — which the interval test forbids.
#include "packoracle/pack3d_heightmap.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "packoracle/error.hpp"
#include "packoracle/heightmap_check.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/resource_limits.hpp"

namespace packoracle {

const char* to_string(ProfileModel m) { return m == ProfileModel::exact ? "exact" : "sampled"; }
const char* to_string(PackOrder o) { return o == PackOrder::input ? "input" : "volume"; }

// ---- column intervals ---------------------------------------------------------------------------

ColumnIntervals::ColumnIntervals(long nx, long ny, Rational floor_z)
    : nx_(nx), ny_(ny), floor_(std::move(floor_z)), cols_(static_cast<std::size_t>(nx * ny)) {}

const std::vector<std::pair<Rational, Rational>>& ColumnIntervals::intervals(long i, long j) const {
  return cols_.at(static_cast<std::size_t>(j * nx_ + i));
}

const Rational& ColumnIntervals::top(long i, long j) const {
  const auto& c = intervals(i, j);
  return c.empty() ? floor_ : c.back().second;
}

const std::pair<Rational, Rational>* ColumnIntervals::collision(long i, long j, const Rational& lo,
                                                                const Rational& hi) const {
  const auto& c = intervals(i, j);
  // the first interval with top > lo (sorted, disjoint); it collides iff its bottom < hi
  auto it = std::upper_bound(c.begin(), c.end(), lo, [](const Rational& v, const auto& iv) { return v < iv.second; });
  if (it != c.end() && it->first < hi) return &*it;
  return nullptr;
}

void ColumnIntervals::insert(long i, long j, const Rational& lo, const Rational& hi) {
  auto& c = cols_.at(static_cast<std::size_t>(j * nx_ + i));
  Rational a = lo, b = hi;
  std::vector<std::pair<Rational, Rational>> out;
  out.reserve(c.size() + 1);
  bool done = false;
  for (auto& iv : c) {
    if (iv.second < a) {
      out.push_back(std::move(iv));
    } else if (b < iv.first) {
      if (!done) out.emplace_back(a, b), done = true;
      out.push_back(std::move(iv));
    } else {  // overlapping or touching: merge
      if (iv.first < a) a = iv.first;
      if (iv.second > b) b = iv.second;
    }
  }
  if (!done) out.emplace_back(a, b);
  c = std::move(out);
}

// ---- profiles -----------------------------------------------------------------------------------

OrientedProfile oriented_profile(const Mesh& mesh, const Pose& orientation, const Rational& pitch, ProfileModel model) {
  Pose rot = orientation;
  rot.translation = {0, 0, 0};
  Mesh m = posed(mesh, rot);
  const Box3 b0 = bounding_box(m);
  OrientedProfile p;
  p.shift = {-b0.min.x, -b0.min.y, 0};
  for (Point3& v : m.vertices) v.x += p.shift.x, v.y += p.shift.y;
  p.box = bounding_box(m);
  const std::vector<ColumnCell> cells =
      model == ProfileModel::exact ? exact_column_profile(m, pitch) : sampled_column_profile(m, pitch);
  p.cells.reserve(cells.size());
  for (const ColumnCell& c : cells) p.cells.push_back({c.i, c.j, c.bottom, c.top});
  return p;
}

Rational lowest_fit(const ColumnIntervals& cols, const OrientedProfile& p, long ax, long ay, const Rational& z_floor) {
  // Start bound (speed only): for a cell with T° > B° whose column's lowest interval [lo, hi] has
  // lo ≤ z_floor + B°, every z ∈ [z_floor, hi − B°) collides (z + B° < hi, z + T° > z + B° ≥ lo).
  Rational z = z_floor;
  for (const ProfileCell& c : p.cells) {
    if (!(c.bottom < c.top)) continue;
    const auto& iv = cols.intervals(ax + c.i, ay + c.j);
    if (iv.empty() || iv.front().first > z_floor + c.bottom) continue;
    const Rational b = iv.front().second - c.bottom;
    if (b > z) z = b;
  }
  std::size_t start = 0;  // the cell that collided last is tried first
  const std::size_t n = p.cells.size();
  for (;;) {
    bool moved = false;
    for (std::size_t k = 0; k < n; ++k) {
      const ProfileCell& c = p.cells[(start + k) % n];
      const auto* iv = cols.collision(ax + c.i, ay + c.j, z + c.bottom, z + c.top);
      if (!iv) continue;
      // every z' in [z, top − B°) still meets this interval: lift to its top
      z = iv->second - c.bottom;
      start = (start + k) % n;
      moved = true;
      break;
    }
    if (!moved) return z;
  }
}

// ---- the packer ---------------------------------------------------------------------------------

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// seeded tie-break key of a candidate (independent of the scan order and the cap)
std::uint64_t tie_key(std::uint64_t seed, std::size_t stone, std::size_t o, long ax, long ay) {
  std::uint64_t h = splitmix(seed);
  for (std::uint64_t v : {std::uint64_t(stone), std::uint64_t(o), std::uint64_t(ax), std::uint64_t(ay)}) h = splitmix(h ^ v);
  return h;
}

long floor_div(const Rational& q) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  if (!f.fits_slong_p() || f > 100000000) throw Error(ErrorCode::resource_limit, "pack3d heightmap: too many grid columns (pitch too small)");
  return f.get_si();
}

struct Candidate {
  std::size_t o = 0;
  long ax = 0, ay = 0;
  Rational z, score;
  bool in_void = false;
  std::uint64_t key = 0;
};

struct Packer {
  const Scene& in;
  const HeightmapPackOptions& opt;
  const Box3& box;
  std::vector<Pose> orients;
  std::map<std::pair<std::size_t, std::size_t>, OrientedProfile> profiles;  // (mesh, o)
  ColumnIntervals cols;
  long nx, ny;

  Packer(const Scene& s, const HeightmapPackOptions& o, std::vector<Pose> ors, long cx, long cy)
      : in(s), opt(o), box(s.box), orients(std::move(ors)), cols(cx, cy, s.box.min.z), nx(cx), ny(cy) {}

  const OrientedProfile& profile(std::size_t mesh, std::size_t o) {
    auto it = profiles.find({mesh, o});
    if (it == profiles.end())
      it = profiles.emplace(std::make_pair(mesh, o), oriented_profile(in.meshes[mesh], orients[o], opt.pitch, opt.profile)).first;
    return it->second;
  }

  // last anchor index along an axis for extent w in a floor of length L (−1: does not fit)
  long last_anchor(const Rational& L, const Rational& w) const { return sgn(L - w) < 0 ? -1 : floor_div((L - w) / opt.pitch); }

  // z below the rest height max_m [H(a+m) − B°(m)] (and the floor): placed in a void
  bool in_void(const OrientedProfile& p, const Candidate& c) const {
    Rational rest = box.min.z - p.box.min.z;
    for (const ProfileCell& m : p.cells) {
      const Rational r = cols.top(c.ax + m.i, c.ay + m.j) - m.bottom;
      if (r > rest) rest = r;
    }
    return c.z < rest;
  }

  // scores anchor (ax, ay) of orientation o; nullopt if it does not fit the container
  std::optional<Candidate> evaluate(const OrientedProfile& p, std::size_t o, long ax, long ay) const {
    Candidate c;
    c.o = o, c.ax = ax, c.ay = ay;
    c.z = lowest_fit(cols, p, ax, ay, box.min.z - p.box.min.z);
    if (c.z + p.box.max.z > box.max.z) return std::nullopt;  // the slabs do not fit under the lid
    Rational raised = 0;
    for (const ProfileCell& m : p.cells) {
      const Rational d = c.z + m.top - cols.top(ax + m.i, ay + m.j);
      if (sgn(d) > 0) raised += d;
    }
    c.score = opt.w_h * raised + opt.w_c * Rational(ax + ay);
    return c;
  }
};

void check_options(const Scene& in, const HeightmapPackOptions& o) {
  if (sgn(o.pitch) <= 0) throw Error(ErrorCode::invalid_argument, "--pitch must be > 0");
  if (sgn(o.w_h) < 0 || sgn(o.w_c) < 0) throw Error(ErrorCode::invalid_argument, "--wh and --wc must be >= 0");
  if (in.container_kind != Scene::ContainerKind::box)
    throw Error(ErrorCode::invalid_argument, "pack3d heightmap: the container must be a box");
}

}  // namespace

HeightmapPackResult pack3d_heightmap(const Scene& in, const HeightmapPackOptions& opt) {
  check_options(in, opt);
  const auto t0 = std::chrono::steady_clock::now();
  auto expired = [&] {
    return opt.time_limit > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= opt.time_limit;
  };
  for (std::size_t s = 0; s < in.stones.size(); ++s) {
    const std::size_t mi = in.stones[s].mesh_index;
    bool first = true;
    for (std::size_t t = 0; t < s; ++t) first = first && in.stones[t].mesh_index != mi;
    if (first) require_valid_solid(in.meshes[mi], static_cast<long>(s));
  }
  const Rational W = in.box.max.x - in.box.min.x, D = in.box.max.y - in.box.min.y;
  // columns cover the floor: ceil(W / h) × ceil(D / h) (the last ones may be partial)
  auto ceil_cols = [&](const Rational& L) { return floor_div(L / opt.pitch) + (Rational(floor_div(L / opt.pitch)) * opt.pitch == L ? 0 : 1); };
  const long cx = ceil_cols(W), cy = ceil_cols(D);
  if (cx * cy > 100000000) throw Error(ErrorCode::resource_limit, "pack3d heightmap: too many grid columns (pitch too small)");
  Packer pk(in, opt, packer_orientations(opt.turns, opt.quaternions), cx, cy);
  HeightmapPackResult r;
  r.orientations = pk.orients;
  r.columns_x = cx, r.columns_y = cy;

  std::vector<std::size_t> order(in.stones.size());
  for (std::size_t s = 0; s < order.size(); ++s) order[s] = s;
  if (opt.order == PackOrder::volume) {
    std::vector<Rational> vol(in.meshes.size());
    for (std::size_t m = 0; m < in.meshes.size(); ++m) vol[m] = mesh_volume(in.meshes[m]);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return vol[in.stones[a].mesh_index] > vol[in.stones[b].mesh_index];
    });
  }
  std::vector<std::optional<Pose>> pose_of(in.stones.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t s = order[k];
    if (expired()) {
      r.complete = false;
      r.untried.assign(order.begin() + static_cast<long>(k), order.end());
      break;
    }
    const std::size_t mi = in.stones[s].mesh_index;
    std::vector<const OrientedProfile*> ps;
    long ax_max = -1, ay_max = -1;
    std::vector<std::pair<long, long>> lim;
    for (std::size_t o = 0; o < pk.orients.size(); ++o) {
      ps.push_back(&pk.profile(mi, o));
      lim.emplace_back(pk.last_anchor(W, ps[o]->box.max.x), pk.last_anchor(D, ps[o]->box.max.y));
      ax_max = std::max(ax_max, lim[o].first), ay_max = std::max(ay_max, lim[o].second);
    }
    std::optional<Candidate> best;
    std::size_t count = 0;
    bool capped = false, stopped = false;
    for (long ay = 0; ay <= ay_max && !capped && !stopped; ++ay) {
      limits::checkpoint();
      if (expired()) stopped = true;
      for (long ax = 0; ax <= ax_max && !capped && !stopped; ++ax)
        for (std::size_t o = 0; o < ps.size() && !capped; ++o) {
          if (ax > lim[o].first || ay > lim[o].second) continue;
          std::optional<Candidate> c = pk.evaluate(*ps[o], o, ax, ay);
          if (!c) continue;
          c->key = tie_key(opt.seed, s, o, ax, ay);
          ++count;
          if (!best || c->score < best->score || (c->score == best->score && c->key < best->key)) best = std::move(c);
          if (opt.max_candidates && count >= opt.max_candidates) capped = true;
        }
    }
    if (stopped) {
      r.complete = false;
      r.untried.assign(order.begin() + static_cast<long>(k), order.end());
      break;
    }
    if (!best) {
      r.unplaced.push_back(s);
      continue;
    }
    const OrientedProfile& p = *ps[best->o];
    best->in_void = pk.in_void(p, *best);
    for (const ProfileCell& m : p.cells) pk.cols.insert(best->ax + m.i, best->ay + m.j, best->z + m.bottom, best->z + m.top);
    HeightmapPlacement pl;
    pl.stone = s, pl.orientation = best->o, pl.ax = best->ax, pl.ay = best->ay;
    pl.z = best->z, pl.score = best->score, pl.in_void = best->in_void, pl.candidates = count;
    pl.pose = pk.orients[best->o];
    pl.pose.translation = {p.shift.x + in.box.min.x + opt.pitch * best->ax, p.shift.y + in.box.min.y + opt.pitch * best->ay, best->z};
    pose_of[s] = pl.pose;
    r.placed.push_back(std::move(pl));
  }
  // the packed scene: the container and the placed stones, in input order
  r.scene = in;
  r.scene.stones.clear();
  for (std::size_t s = 0; s < in.stones.size(); ++s) {
    if (!pose_of[s]) continue;
    SceneStone st = in.stones[s];
    st.pose = *pose_of[s];
    st.placed = posed(in.meshes[st.mesh_index], st.pose);
    r.scene.stones.push_back(std::move(st));
  }
  return r;
}

}  // namespace packoracle
