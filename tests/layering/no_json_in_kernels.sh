#!/usr/bin/env bash
# Issue #9 ("typed results first"): no kernel includes the JSON layer. Kernels are the sources in
# src/{core,geom2d,nest2d,certify2d,geom3d,pack3d} and the public headers in include/packoracle/
# other than the io headers (*_json.hpp, json_io.hpp, layout_formats.hpp). A kernel file fails if it
# includes <nlohmann/...> or any packoracle header that (transitively) includes it.
# Usage: no_json_in_kernels.sh SOURCE_ROOT
set -u
root=${1:?usage: $0 SOURCE_ROOT}
cd "$root" || exit 2
inc=include/packoracle
is_io_header() { case "$(basename "$1")" in *_json.hpp | json_io.hpp | layout_formats.hpp) return 0 ;; esac; return 1; }
includes_of() { sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]\([^>"]*\)[>"].*/\1/p' "$1"; }

# J: headers (as "packoracle/x.hpp") that reach nlohmann, by fixed point over include/packoracle.
declare -A json=()
changed=1
while [ $changed = 1 ]; do
  changed=0
  for h in "$inc"/*.hpp; do
    name="packoracle/$(basename "$h")"
    [ -n "${json[$name]:-}" ] && continue
    for i in $(includes_of "$h"); do
      if [[ $i == nlohmann/* || -n "${json[$i]:-}" ]]; then json[$name]=1; changed=1; break; fi
    done
  done
done

bad=0
files=$(ls src/core/* src/geom2d/* src/nest2d/* src/certify2d/* src/geom3d/* src/pack3d/* "$inc"/*.hpp 2>/dev/null)
for f in $files; do
  case "$f" in *.cpp | *.hpp | *.h) ;; *) continue ;; esac
  [[ $f == $inc/* ]] && is_io_header "$f" && continue
  for i in $(includes_of "$f"); do
    if [[ $i == nlohmann/* || -n "${json[$i]:-}" ]]; then
      echo "FAIL: kernel file $f includes $i (the JSON layer; writers/readers belong in src/io)"
      bad=1
    fi
  done
done
[ $bad = 0 ] && echo "ok: no kernel includes the JSON layer (${#json[@]} io headers reach nlohmann)"
exit $bad
