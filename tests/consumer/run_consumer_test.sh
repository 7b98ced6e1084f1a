#!/usr/bin/env bash
# CTest `library.consumer` (issue #9): install the current build into a temporary prefix, check the
# installed tree (public headers only, static libraries, CLI, CMake package, pkg-config file), then
# build tests/consumer against it with find_package and with pkg-config and run it.
# Usage: run_consumer_test.sh BUILD_DIR CONSUMER_SOURCE_DIR CXX VERSION
set -u
build=${1:?} src=${2:?} cxx=${3:?} version=${4:?}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/packoracle-consumer.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }

# The installed tree.
[ -f "$prefix/include/packoracle/nest2d.hpp" ] || fail "public headers not installed"
[ -e "$prefix/include/src" ] && fail "private src/ headers installed"
[ "$(ls "$prefix/include")" = packoracle ] || fail "include/ holds more than packoracle/: $(ls "$prefix/include")"
grep -rl '#include "src/' "$prefix/include" && fail "a public header includes a private src/ header"
config=$(find "$prefix" -name packoracleConfig.cmake | head -1)
[ -n "$config" ] || fail "packoracleConfig.cmake not installed"
[ -f "$(dirname "$config")/packoracleConfigVersion.cmake" ] || fail "packoracleConfigVersion.cmake not installed"
for lib in core nest2d certify2d 3d; do
  [ -n "$(find "$prefix" -name "libpackoracle_$lib.a")" ] || fail "libpackoracle_$lib.a not installed"
done
pc=$(find "$prefix" -name packoracle.pc | head -1)
[ -n "$pc" ] || fail "packoracle.pc not installed"
"$prefix/bin/packoracle" --version | grep -qx "packoracle $version" || fail "installed CLI: --version is not $version"

# find_package(packoracle 0.2) + packoracle::packoracle.
cmake -G Ninja -S "$src" -B "$tmp/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "consumer configure"; }
cmake --build "$tmp/cmake-build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "consumer build"; }
"$tmp/cmake-build/consumer" || fail "consumer (CMake package) checks"

# The version file refuses other minor versions (0.x: SameMinorVersion).
for want in 0.1 0.3; do
  if cmake -G Ninja -S "$src" -B "$tmp/cmake-$want" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
       -DPACKORACLE_WANTED=$want >"$tmp/configure-$want.log" 2>&1; then
    fail "find_package(packoracle $want) accepted version $version"
  fi
done

# pkg-config: the same program, flags from packoracle.pc only.
flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs packoracle) || fail "pkg-config packoracle"
"$cxx" -std=c++17 -O1 "$src/main.cpp" -o "$tmp/consumer-pc" $flags || fail "consumer build with pkg-config flags: $flags"
"$tmp/consumer-pc" >/dev/null || fail "consumer (pkg-config) checks"
# ... and a private header is not reachable with those flags.
cd "$tmp" && echo '#include "src/nest2d/nest_internal.hpp"' | "$cxx" -std=c++17 -fsyntax-only -x c++ - $flags 2>/dev/null &&
  fail "a private src/ header is reachable from the installed include path"
echo "consumer test passed: $prefix"
