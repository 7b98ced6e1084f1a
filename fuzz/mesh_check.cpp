// fuzz_mesh_check — check_mesh on small decoded meshes (§2, issue #4, #13): random triangles over
// 4–8 lattice vertices, or a tetrahedron / cube / two tetrahedra template with decoded (perturbed)
// corners, then some faces flipped or dropped — closed, open, inverted, degenerate and
// self-intersecting meshes. Invariant: fuzz/mesh_verify.hpp (counts recomputed from the face list,
// closed-mesh volume about another origin, `valid` consistent); a single non-degenerate tetrahedron
// is valid iff it is outward, with volume |det|/6.
#include "fuzz/mesh_verify.hpp"

using namespace packoracle;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  fuzz::Bytes in(data, size);
  return fuzz::guarded([&] {
    Mesh m;
    const int mode = static_cast<int>(in.range(0, 3));
    auto vertex = [&](long x, long y, long z) {
      m.vertices.push_back({in.coord(1) + 3 * x, in.coord(1) + 3 * y, in.coord(1) + 3 * z});
    };
    using F = std::array<uint32_t, 3>;
    if (mode == 0) {
      const int nv = static_cast<int>(in.range(4, 8)), nf = static_cast<int>(in.range(1, 12));
      for (int i = 0; i < nv; ++i) vertex(0, 0, 0);
      for (int i = 0; i < nf; ++i)
        m.faces.push_back({static_cast<uint32_t>(in.range(0, nv - 1)), static_cast<uint32_t>(in.range(0, nv - 1)),
                           static_cast<uint32_t>(in.range(0, nv - 1))});
    } else if (mode == 1 || mode == 3) {
      for (int t = 0; t < (mode == 3 ? 2 : 1); ++t) {
        const uint32_t o = static_cast<uint32_t>(m.vertices.size());
        vertex(0, 0, 0), vertex(1, 0, 0), vertex(0, 1, 0), vertex(0, 0, 1);
        for (const F& f : {F{0, 2, 1}, F{0, 1, 3}, F{1, 2, 3}, F{0, 3, 2}}) m.faces.push_back({f[0] + o, f[1] + o, f[2] + o});
      }
    } else {
      for (long z = 0; z < 2; ++z)
        for (long y = 0; y < 2; ++y)
          for (long x = 0; x < 2; ++x) vertex(x, y, z);
      for (const F& f : {F{0, 2, 1}, F{1, 2, 3}, F{4, 5, 6}, F{5, 7, 6}, F{0, 1, 4}, F{1, 5, 4}, F{2, 6, 3}, F{3, 6, 7},
                         F{0, 4, 2}, F{2, 4, 6}, F{1, 3, 5}, F{3, 7, 5}})
        m.faces.push_back(f);
    }
    const int edits = static_cast<int>(in.range(0, 2));
    for (int e = 0; e < edits && !m.faces.empty(); ++e) {
      const size_t k = static_cast<size_t>(in.range(0, static_cast<long>(m.faces.size()) - 1));
      if (in.byte() & 1) std::swap(m.faces[k][1], m.faces[k][2]);
      else m.faces.erase(m.faces.begin() + static_cast<long>(k));
    }
    MeshCheckOptions opt;
    opt.require_simple = in.byte() & 1;
    const MeshReport r = check_mesh(m, opt);
    fuzz::verify_mesh_report(m, r);
    if (mode == 1 && edits == 0) {
      const Rational d = fuzz::det3(m.vertices[1], m.vertices[2], m.vertices[3], m.vertices[0]);
      if (d != 0) {
        // faces (0,2,1),(0,1,3),(1,2,3),(0,3,2) are outward exactly when det(v1−v0, v2−v0, v3−v0) > 0
        FUZZ_CHECK(r.valid == (d > 0), "single tetrahedron: valid iff outward");
        FUZZ_CHECK(r.volume == d / 6, "single tetrahedron: volume is det/6");
      }
    }
  });
}
