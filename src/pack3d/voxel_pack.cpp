// The exact voxel deepest-bottom-left packer (issue #11 §2.3) with void-fill relaxation (§2.4), the
// optional exact translation settle and certify3d; see packoracle/pack3d_voxel.hpp, docs/pack3d.md.
// The feasible anchors are the zero set of the correlation O ⋆ M; the scan evaluates "(O ⋆ M)[a] ≠ 0"
// with row bitsets (a blocked bit = one product O[a+k]·M[k] = 1), in the order (a_z, a_x, a_y), and
// stops at the first zero.
#include <algorithm>
#include <chrono>
#include <numeric>

#include "packoracle/error.hpp"
#include "packoracle/mesh_check.hpp"
#include "packoracle/pack3d_voxel.hpp"
#include "packoracle/resource_limits.hpp"
#include "src/pack3d/solid_ops.hpp"

namespace packoracle {

std::size_t VoxelPackResult::placed_count() const {
  return static_cast<std::size_t>(std::count_if(stones.begin(), stones.end(), [](const VoxelStone& s) { return s.placed; }));
}

namespace {

struct TimeUp {};

struct Deadline {
  bool on = false;
  std::chrono::steady_clock::time_point at;
  void check() const {
    limits::checkpoint();
    if (on && std::chrono::steady_clock::now() >= at) throw TimeUp{};
  }
};

// A stone's occupied voxels as rows along y: row (r, p) = mask z-offset r, x-offset p, with the
// y-offsets q of its occupied voxels (offsets from mask.lo).
struct Mask {
  std::array<long, 3> lo{0, 0, 0}, n{0, 0, 0};
  struct Row {
    long r, p;
    std::vector<long> qs;
  };
  std::vector<Row> rows;
  std::size_t count = 0;
};

Mask to_mask(const VoxelGrid& g) {
  Mask m;
  m.lo = g.lo, m.n = g.n;
  for (long z = 0; z < g.n[2]; ++z)
    for (long x = 0; x < g.n[0]; ++x) {
      Mask::Row row{z, x, {}};
      for (long y = 0; y < g.n[1]; ++y)
        if (g.cells[static_cast<std::size_t>((z * g.n[0] + x) * g.n[1] + y)]) row.qs.push_back(y);
      m.count += row.qs.size();
      if (!row.qs.empty()) m.rows.push_back(std::move(row));
    }
  return m;
}

// The container's blocked voxels as bit rows over y (bit set = occupied), with the stones added.
class FreeSpace {
 public:
  FreeSpace(const VoxelGrid& c, const Deadline& dl) : n_(c.n), words_((c.n[1] + 63) / 64), dl_(dl) {
    bits_.assign(static_cast<std::size_t>(n_[2] * n_[0]) * words_, 0);
    for (long z = 0; z < n_[2]; ++z)
      for (long x = 0; x < n_[0]; ++x)
        for (long y = 0; y < n_[1]; ++y)
          if (c.cells[static_cast<std::size_t>((z * n_[0] + x) * n_[1] + y)]) set(z, x, y, true);
  }
  // b = container index of the mask box corner (anchor a = b − mask.lo).
  void mark(const Mask& m, const std::array<long, 3>& b, bool on) {
    for (const auto& row : m.rows)
      for (long q : row.qs) set(b[2] + row.r, b[0] + row.p, b[1] + q, on);
  }
  // Lexicographically first (b_z, b_x, b_y) with b_z ≤ max_bz where the mask meets no blocked voxel.
  std::optional<std::array<long, 3>> first_free(const Mask& m, long max_bz) const {
    if (m.rows.empty()) return std::nullopt;
    const long nbz = n_[2] - m.n[2], nbx = n_[0] - m.n[0], nby = n_[1] - m.n[1];
    if (nbz < 0 || nbx < 0 || nby < 0) return std::nullopt;
    const long nb = nby + 1;
    const std::size_t bw = static_cast<std::size_t>((nb + 63) / 64);
    std::vector<std::uint64_t> blocked(bw);
    const std::uint64_t last_mask = (nb % 64) ? ((std::uint64_t(1) << (nb % 64)) - 1) : ~std::uint64_t(0);
    for (long bz = 0; bz <= std::min(nbz, max_bz); ++bz) {
      dl_.check();
      for (long bx = 0; bx <= nbx; ++bx) {
        std::fill(blocked.begin(), blocked.end(), 0);
        bool full = false;
        for (const auto& row : m.rows) {
          const std::uint64_t* src = &bits_[static_cast<std::size_t>((bz + row.r) * n_[0] + bx + row.p) * words_];
          for (long q : row.qs) {
            const std::size_t qw = static_cast<std::size_t>(q / 64);
            const unsigned qb = static_cast<unsigned>(q % 64);
            for (std::size_t w = 0; w < bw; ++w) {
              const std::size_t s0 = w + qw;
              std::uint64_t v = s0 < words_ ? src[s0] >> qb : 0;
              if (qb && s0 + 1 < words_) v |= src[s0 + 1] << (64 - qb);
              blocked[w] |= v;
            }
          }
          full = true;
          for (std::size_t w = 0; w + 1 < bw && full; ++w) full = blocked[w] == ~std::uint64_t(0);
          full = full && (blocked[bw - 1] & last_mask) == last_mask;
          if (full) break;
        }
        if (full) continue;
        for (std::size_t w = 0; w < bw; ++w) {
          const std::uint64_t freeb = ~blocked[w] & (w + 1 == bw ? last_mask : ~std::uint64_t(0));
          if (freeb) return std::array<long, 3>{bx, static_cast<long>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(freeb))), bz};
        }
      }
    }
    return std::nullopt;
  }

 private:
  void set(long z, long x, long y, bool on) {
    std::uint64_t& w = bits_[static_cast<std::size_t>(z * n_[0] + x) * words_ + static_cast<std::size_t>(y / 64)];
    const std::uint64_t bit = std::uint64_t(1) << (y % 64);
    w = on ? (w | bit) : (w & ~bit);
  }
  std::array<long, 3> n_;
  std::size_t words_;
  std::vector<std::uint64_t> bits_;
  const Deadline& dl_;
};

std::array<long, 3> corner(const Mask& m, const std::array<long, 3>& a) { return {a[0] + m.lo[0], a[1] + m.lo[1], a[2] + m.lo[2]}; }
std::array<long, 3> anchor_of(const Mask& m, const std::array<long, 3>& b) { return {b[0] - m.lo[0], b[1] - m.lo[1], b[2] - m.lo[2]}; }

struct Candidate {
  std::array<long, 3> a;
  std::size_t o;
};

// §2.4 key: (a_z, height, a_x, a_y, o); a deeper anchor than `below` (a_z < below) only.
std::optional<Candidate> deepest(const FreeSpace& fs, const std::vector<Mask>& masks, const std::vector<Rational>& heights,
                                 long below) {
  std::optional<Candidate> best;
  for (std::size_t o = 0; o < masks.size(); ++o) {
    const long lim = (best ? best->a[2] : below - 1);
    auto b = fs.first_free(masks[o], lim + masks[o].lo[2]);
    if (!b) continue;
    const auto a = anchor_of(masks[o], *b);
    if (a[2] > lim) continue;
    bool better = !best;
    if (best) {
      const auto& c = *best;
      if (a[2] != c.a[2]) better = a[2] < c.a[2];
      else if (heights[o] != heights[c.o]) better = heights[o] < heights[c.o];
      else better = std::make_pair(a[0], a[1]) < std::make_pair(c.a[0], c.a[1]);
    }
    if (better) best = Candidate{a, o};
  }
  return best;
}

VoxelRelaxation relax(FreeSpace& fs, const std::vector<std::vector<Mask>>& masks, const std::vector<std::vector<Rational>>& heights,
                      std::vector<VoxelSlot>& slots, const std::vector<std::size_t>& order, std::size_t max_rounds,
                      std::vector<char>* certified) {
  VoxelRelaxation r;
  if (certified) certified->assign(slots.size(), 0);
  while (r.rounds < max_rounds) {
    std::size_t moved = 0;
    long max_dz = 0;
    for (std::size_t s : order) {
      VoxelSlot& sl = slots[s];
      if (!sl.anchor) continue;
      const Mask& cur = masks[s][sl.orientation];
      fs.mark(cur, corner(cur, *sl.anchor), false);  // lift
      const auto c = deepest(fs, masks[s], heights[s], (*sl.anchor)[2]);
      if (c) {
        max_dz = std::max(max_dz, (*sl.anchor)[2] - c->a[2]);
        sl.anchor = c->a, sl.orientation = c->o;
        ++sl.moves;
        ++moved;
      }
      const Mask& now = masks[s][sl.orientation];
      fs.mark(now, corner(now, *sl.anchor), true);
    }
    ++r.rounds;
    r.moved_per_round.push_back(moved);
    r.max_dz_per_round.push_back(max_dz);
    if (moved == 0) {
      r.fixpoint = true;
      if (certified)
        for (std::size_t s : order) (*certified)[s] = slots[s].anchor ? 1 : 0;
      break;
    }
  }
  return r;
}

bool is_identity(const Pose& p) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (p.rotation[i][j] != (i == j ? 1 : 0)) return false;
  return sgn(p.translation.x) == 0 && sgn(p.translation.y) == 0 && sgn(p.translation.z) == 0;
}

// One stone mesh in one orientation: posed mesh (translation 0), its bbox min ℓ, height, mask.
struct Oriented {
  Point3 ell;
  Rational height;
  Mask mask;
};

Oriented orient(const Mesh& m, const Pose& o, const detail3d::ExactSolid& solid, const Rational& v, VoxelOccupancy model) {
  const Mesh pm = posed(m, o);
  const Box3 bb = bounding_box(pm);
  // p is in R·m iff Rᵀp is in m (R exactly orthonormal: packer_orientations poses are rigid)
  const Matrix3& r = o.rotation;
  auto inside = [&](const Point3& p) {
    const Point3 q{r[0][0] * p.x + r[1][0] * p.y + r[2][0] * p.z, r[0][1] * p.x + r[1][1] * p.y + r[2][1] * p.z,
                   r[0][2] * p.x + r[1][2] * p.y + r[2][2] * p.z};
    return solid.side(q);
  };
  Oriented out{bb.min, bb.max.z - bb.min.z, to_mask(voxelize_solid(pm, bb.min, v, model, inside))};
  return out;
}

Pose pose_at(const Pose& o, const Point3& g0, const Rational& v, const Point3& ell, const std::array<long, 3>& a) {
  Pose p = o;
  p.translation = {g0.x + v * a[0] - ell.x, g0.y + v * a[1] - ell.y, g0.z + v * a[2] - ell.z};
  return p;
}

}  // namespace

VoxelRelaxation relax_voxels(const VoxelGrid& container, const std::vector<std::vector<VoxelGrid>>& masks,
                             const std::vector<std::vector<Rational>>& heights, std::vector<VoxelSlot>& slots,
                             const std::vector<std::size_t>& order, std::size_t max_rounds, std::vector<char>* certified) {
  const Deadline dl;
  FreeSpace fs(container, dl);
  std::vector<std::vector<Mask>> ms(masks.size());
  for (std::size_t s = 0; s < masks.size(); ++s)
    for (const VoxelGrid& g : masks[s]) ms[s].push_back(to_mask(g));
  for (std::size_t s = 0; s < slots.size(); ++s)
    if (slots[s].anchor) fs.mark(ms[s][slots[s].orientation], corner(ms[s][slots[s].orientation], *slots[s].anchor), true);
  return relax(fs, ms, heights, slots, order, max_rounds, certified);
}

VoxelPackResult pack3d_voxel(const Scene& in, const VoxelPackOptions& opt) {
  const Rational& v = opt.voxel;
  if (sgn(v) <= 0) throw Error(ErrorCode::invalid_argument, "pack3d voxel: --voxel must be > 0");
  const std::size_t n = in.stones.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!is_identity(in.stones[i].pose))
      throw Error(ErrorCode::invalid_argument, "pack3d voxel: stone '" + in.stones[i].id + "' carries a pose (the packer's input stones have none)",
                  static_cast<long>(i));
  for (std::size_t m = 0; m < in.meshes.size(); ++m)
    for (std::size_t i = 0; i < n; ++i)
      if (in.stones[i].mesh_index == m) {
        require_valid_solid(in.meshes[m], static_cast<long>(i));
        break;
      }
  Deadline dl;
  if (opt.time_limit_seconds > 0)
    dl.on = true, dl.at = std::chrono::steady_clock::now() + std::chrono::nanoseconds(static_cast<long long>(opt.time_limit_seconds * 1e9));

  VoxelPackResult res;
  res.voxel = v;
  res.occupancy = opt.occupancy;
  res.grid_origin = in.box.min;
  res.orientations = packer_orientations(opt.turns, opt.quaternions);
  const std::size_t no = res.orientations.size();
  const VoxelGrid cont = container_voxels(in, v);
  res.grid = cont.n;
  res.container_blocked = cont.count();

  // masks per distinct mesh (repeated copies share them)
  std::vector<std::vector<Oriented>> per_mesh(in.meshes.size());
  std::vector<Rational> volume(n);
  for (std::size_t i = 0; i < n; ++i) volume[i] = mesh_volume(in.meshes[in.stones[i].mesh_index]);
  res.order.resize(n);
  std::iota(res.order.begin(), res.order.end(), std::size_t(0));
  if (opt.order == VoxelOrder::volume)
    std::stable_sort(res.order.begin(), res.order.end(), [&](std::size_t a, std::size_t b) { return volume[a] > volume[b]; });

  res.stones.resize(n);
  std::vector<VoxelSlot> slots(n);
  std::vector<std::vector<Mask>> masks(n);
  std::vector<std::vector<Rational>> heights(n);
  FreeSpace fs(cont, dl);
  try {
    for (std::size_t s : res.order) {
      VoxelStone& st = res.stones[s];
      st.input = s;
      st.id = in.stones[s].id;
      const std::size_t mi = in.stones[s].mesh_index;
      if (per_mesh[mi].empty()) {
        const detail3d::ExactSolid solid(in.meshes[mi]);
        for (const Pose& o : res.orientations) {
          dl.check();
          per_mesh[mi].push_back(orient(in.meshes[mi], o, solid, v, opt.occupancy));
        }
      }
      for (const Oriented& o : per_mesh[mi]) masks[s].push_back(o.mask), heights[s].push_back(o.height);
      // §2.3: per orientation its DBL anchor; the lowest top wins (ties: a_z, a_x, a_y, orientation)
      std::optional<Candidate> best;
      Rational best_top;
      for (std::size_t o = 0; o < no; ++o) {
        const Oriented& ori = per_mesh[mi][o];
        long lim = res.grid[2];
        if (best) {
          const Rational q = (best_top - ori.height) / v;  // a_z·v + height ≤ best top
          if (sgn(q) < 0) continue;
          mpz_class f;
          mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
          lim = std::min(lim, f.get_si());
        }
        auto b = fs.first_free(ori.mask, lim + ori.mask.lo[2]);
        if (!b) continue;
        const auto a = anchor_of(ori.mask, *b);
        const Rational top = v * a[2] + ori.height;
        bool better = !best || top < best_top;
        if (best && top == best_top)
          better = std::make_tuple(a[2], a[0], a[1]) < std::make_tuple(best->a[2], best->a[0], best->a[1]);
        if (better) best = Candidate{a, o}, best_top = top;
      }
      if (!best) continue;
      slots[s].anchor = best->a, slots[s].orientation = best->o;
      fs.mark(per_mesh[mi][best->o].mask, corner(per_mesh[mi][best->o].mask, best->a), true);
      st.placed_a_z = best->a[2];
    }
    std::vector<char> certified;
    res.relaxation = relax(fs, masks, heights, slots, res.order, opt.max_rounds, &certified);
    for (std::size_t s = 0; s < n; ++s) res.stones[s].no_deeper_anchor = certified[s] != 0;
  } catch (const TimeUp&) {
    res.time_limit_hit = true;
  }

  // the packed scene: placed stones in input order, exact poses at their anchors
  res.scene = in;
  res.scene.stones.clear();
  for (std::size_t s = 0; s < n; ++s) {
    VoxelStone& st = res.stones[s];
    st.input = s;
    st.id = in.stones[s].id;
    st.id_is_number = in.stones[s].id_is_number;
    if (!slots[s].anchor) continue;
    const Oriented& ori = per_mesh[in.stones[s].mesh_index][slots[s].orientation];
    st.placed = true;
    st.orientation = slots[s].orientation;
    st.anchor = *slots[s].anchor;
    st.voxels = ori.mask.count;
    st.voxel_pose = pose_at(res.orientations[st.orientation], res.grid_origin, v, ori.ell, st.anchor);
    st.relax_moves = slots[s].moves;
    SceneStone ss = in.stones[s];
    ss.pose = st.voxel_pose;
    ss.placed = posed(in.meshes[ss.mesh_index], ss.pose);
    res.scene.stones.push_back(std::move(ss));
    res.scene_input.push_back(s);
  }
  if (opt.settle && !res.time_limit_hit && !res.scene.stones.empty()) res.settle = settle(res.scene);
  for (std::size_t i = 0; i < res.scene.stones.size(); ++i) res.stones[res.scene_input[i]].pose = res.scene.stones[i].pose;
  res.certify = certify3d(res.scene);
  if (!res.certify.feasible)
    throw Error(ErrorCode::internal, "pack3d voxel: certify3d rejects the packed scene (a bug: the voxel model is conservative)");
  return res;
}

}  // namespace packoracle
