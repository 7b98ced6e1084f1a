#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets (issue #13) into OUT/<target>/ from the test fixtures
# and the shared data. Shared data is never copied into the repository: only into the build dir.
# Usage: make_seeds.sh DATA_DIR FIXTURES_DIR OUT_DIR
set -euo pipefail
data="$1"; fix="$2"; out="$3"
tmp="$out.tmp.$$"; rm -rf "$tmp"; mkdir -p "$tmp"
for t in number shape_json layout_packoracle layout_jagua layout_frahan mesh_obj mesh_ply mesh_off \
         mesh_stl_ascii mesh_stl_binary scene_json nfp ifp feasible certify mesh_check certify3d; do
  mkdir -p "$tmp/$t"
done
small() { find "$@" -maxdepth 1 -type f -size -33k 2>/dev/null | sort; }  # files under 32 KiB
cpall() { local dst="$1"; shift; local f; for f in "$@"; do cp "$f" "$tmp/$dst/$(basename "$f")"; done; }
# fixtures
cpall shape_json $(small "$fix/shapes" "$fix/cli2d")
cpall layout_packoracle $(small "$fix/certify2d" | grep -v solution | grep -v instance)
cpall layout_frahan $(small "$fix/certify2d" | grep frahan)
cpall scene_json $(small "$fix/scene3d" | grep '\.json$')
cpall mesh_obj $(small "$fix/geom3d" | grep '\.obj$')
cpall mesh_off $(small "$fix/geom3d" "$fix/scene3d" | grep '\.off$')
cpall mesh_ply $(small "$fix/geom3d" | grep '\.ply$')
cpall mesh_stl_ascii $(small "$fix/geom3d" | grep '\.stl$' | grep -v _bin)
cpall mesh_stl_binary $(small "$fix/geom3d" | grep '_bin.*\.stl$')
# shared data: Frahan fixtures, small stones and edge cases, jagua instance + solution pairs
cpall layout_frahan $(small "$data/frahan2d" | grep '\.json$')
cpall mesh_obj $(small "$data/stones3d/edge_cases" | grep '\.obj$')
cpall mesh_obj $(find "$data/stones3d/epfl_stonepacking3d_ex19" -name '*.obj' -size -60k | sort | head -n 6)
/usr/bin/python3 - "$data" "$fix" "$tmp/layout_jagua" <<'PY'
import os, sys
data, fix, out = sys.argv[1:4]
SEP = b"\n===SOLUTION===\n"   # fuzz/layout_jagua.cpp: instance bytes, SEP, solution bytes
def pair(inst, sol, name):
    if os.path.getsize(inst) > 40000 or os.path.getsize(sol) > 40000: return
    with open(os.path.join(out, name), "wb") as f:
        f.write(open(inst, "rb").read() + SEP + open(sol, "rb").read())
import json
recs = os.path.join(data, "esicup/solutions/sparrow_records")
for s in sorted(os.listdir(recs)) if os.path.isdir(recs) else []:
    if not s.endswith(".solution.json"): continue
    p = os.path.join(recs, s)
    try: inst = json.load(open(p))["instance"]
    except Exception: continue
    ip = os.path.join(data, "esicup", inst)
    if os.path.isfile(ip): pair(ip, p, s)
c2 = os.path.join(fix, "certify2d")
for s in sorted(os.listdir(c2)):
    if s.endswith(".solution.json"):
        stem = s[: -len(".solution.json")].replace("_overlap", "").replace("_bad", "")
        ip = os.path.join(c2, stem + ".instance.json")
        if os.path.isfile(ip): pair(ip, os.path.join(c2, s), s)
PY
rm -rf "$out"; mv "$tmp" "$out"
echo "make_seeds.sh: $(find "$out" -type f | wc -l) seed files in $out"
