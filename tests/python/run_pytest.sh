#!/bin/sh
# CTest driver of the Python tests (cmake/post/python.cmake):
#   run_pytest.sh PYTHON MODULE_DIR TEST_DIR [--fresh-seed] [pytest args]
# Exit 77 (Skipped) when the pybind11 module was not built. --fresh-seed: Hypothesis seed from
# PACKORACLE_FRESH_SEED (or /dev/urandom), printed, with the "fresh" profile (not derandomized).
py="$1"; moddir="$2"; testdir="$3"; shift 3
if ! ls "$moddir"/packoracle/_core*.so >/dev/null 2>&1; then
  echo "SKIP: the Python module was not built (PACKORACLE_PYTHON=OFF or pybind11 missing)"
  exit 77
fi
profile="--hypothesis-profile=fixed"
fresh=0
for a in "$@"; do
  shift
  if [ "$a" = "--fresh-seed" ]; then fresh=1; else set -- "$@" "$a"; fi
done
if [ "$fresh" = 1 ]; then
  seed="${PACKORACLE_FRESH_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}"
  echo "PACKORACLE_FRESH_SEED=$seed (Hypothesis --hypothesis-seed=$seed, profile fresh)"
  profile="--hypothesis-profile=fresh --hypothesis-seed=$seed"
fi
cd "$testdir" || exit 1
PYTHONPATH="$moddir${PYTHONPATH:+:$PYTHONPATH}" exec "$py" -m pytest -q -p no:cacheprovider -rs $profile . "$@"
