# Benchmarks are not tests: build with `cmake --build build --target benchmarks`, run the
# executables, and record the figures in docs/benchmarks.md with the command that produced them.
# Peers: Clipper1 (libpolyclipping-dev) integer Minkowski sums, GEOS (libgeos-dev) floating-point
# overlap checks — measured in the same run as packoracle.
add_custom_target(benchmarks)
pkg_check_modules(POLYCLIPPING IMPORTED_TARGET polyclipping)
find_library(GEOS_C_LIB geos_c)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE packoracle_core packoracle_nest2d packoracle_certify2d packoracle_3d CGAL::CGAL)
  if(POLYCLIPPING_FOUND)
    target_link_libraries(${name} PRIVATE PkgConfig::POLYCLIPPING)
  endif()
  if(GEOS_C_LIB)
    target_link_libraries(${name} PRIVATE ${GEOS_C_LIB})
  endif()
  target_compile_definitions(${name} PRIVATE PACKORACLE_DATA_DEFAULT="${PACKORACLE_DATA_DEFAULT}")
  add_dependencies(benchmarks ${name})
endforeach()
