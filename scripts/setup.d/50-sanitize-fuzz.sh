#!/usr/bin/env bash
# Issue #13: the ASan+UBSan build with the libFuzzer targets, in build-san (clang-14). The main build's
# sanitize.* and fuzz.* CTest tests run it (cmake/post/fuzz.cmake, docs/robustness.md); the seed
# corpora from the fixtures and the shared data are built into build-san/fuzz-seeds (never committed).
set -euo pipefail
cd "$(dirname "$0")/../.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPACKORACLE_SANITIZE=ON -DPACKORACLE_FUZZ=ON -DPACKORACLE_PYTHON=OFF "${launcher[@]}"  # no sanitized Python module: CI time
cmake --build build-san -j "${PACKORACLE_JOBS:-2}"
data="${PACKORACLE_DATA:-../shared/data}"
if [ -d "$data" ]; then
  bash fuzz/make_seeds.sh "$data" tests/fixtures build-san/fuzz-seeds
else
  echo "50-sanitize-fuzz.sh: no shared data at $data: the fuzz.* tests will SKIP"
fi
