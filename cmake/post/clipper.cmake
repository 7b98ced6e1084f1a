# Clipper1 (Debian libpolyclipping-dev) in the library: `diff nfp --against clipper1` builds the
# candidate NFP with Clipper1's integer MinkowskiSum (src/nest2d/diff_clipper.cpp, issue #8 item 3).
# Own prefix, so benchmarks/CMakeLists.txt's pkg_check_modules(POLYCLIPPING ...) stays independent.
pkg_check_modules(PACKORACLE_CLIPPER REQUIRED IMPORTED_TARGET polyclipping)
target_link_libraries(packoracle_nest2d PUBLIC PkgConfig::PACKORACLE_CLIPPER)
