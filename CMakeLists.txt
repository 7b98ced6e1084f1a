cmake_minimum_required(VERSION 3.16)
project(packoracle VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Position-independent static libraries: the Python module (a shared object) links them (issue #9).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O2, not -O3: CGAL-heavy translation units compile noticeably faster and run as fast.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

# Trap (design card): Debian's CGAL config turns BUILD_TESTING off, so CTest comes first.
include(CTest)
find_package(CGAL 5.5 REQUIRED)      # header-only; with GMPXX, CGAL::Exact_rational is mpq_class
find_package(Boost REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
find_package(Threads REQUIRED)

set(PACKORACLE_DATA_DEFAULT "${CMAKE_SOURCE_DIR}/../shared/data")

# Build parts, one file per concern (sanitizers, fuzzing, LP solver, Python, install, ...):
# cmake/pre/*.cmake run before the targets are defined (options, compiler flags, find_package),
# cmake/post/*.cmake after them (extra targets, install rules). Sorted, so the order is fixed.
file(GLOB PACKORACLE_PRE_PARTS ${CMAKE_SOURCE_DIR}/cmake/pre/*.cmake)
list(SORT PACKORACLE_PRE_PARTS)
foreach(part ${PACKORACLE_PRE_PARTS})
  include(${part})
endforeach()

# --- libraries -------------------------------------------------------------------------------
# One static library per layer, so a layer builds and tests on its own. Files named *_cgal.cpp
# are the few CGAL-heavy translation units (each ~30–90 s and 1–3 GB to compile); the rest is
# plain C++ over GMP.
function(packoracle_layer name)
  set(dirs ${ARGN})
  set(globs)
  foreach(d ${dirs})
    list(APPEND globs ${CMAKE_SOURCE_DIR}/src/${d}/*.cpp)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${globs})
  if(NOT sources)  # a layer not written yet
    set(sources ${CMAKE_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${sources} "// empty layer\n")
  endif()
  add_library(${name} STATIC ${sources})
  # Only include/ is public (issue #9); the root (private src/ headers) is each target's own.
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                             PRIVATE ${CMAKE_SOURCE_DIR})
  # CGAL is header-only and private: not exported (its link needs, gmp and mpfr, are public here).
  target_link_libraries(${name} PUBLIC nlohmann_json::nlohmann_json PkgConfig::GMPXX PkgConfig::MPFR
                        Threads::Threads PRIVATE $<BUILD_INTERFACE:CGAL::CGAL>)
  target_compile_definitions(${name} PUBLIC PACKORACLE_VERSION="${PROJECT_VERSION}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

packoracle_layer(packoracle_core core geom2d io)          # numbers, errors, JSON, shapes, predicates, Booleans
packoracle_layer(packoracle_nest2d nest2d)                # NFP, IFP, feasible set, bottom-left (§1.2–1.5)
packoracle_layer(packoracle_certify2d certify2d)          # layout certification (issue #3)
packoracle_layer(packoracle_3d geom3d pack3d io/3d)       # meshes, scenes (§2, issue #4); io/3d: their readers/writers
target_link_libraries(packoracle_nest2d PUBLIC packoracle_core)
target_link_libraries(packoracle_certify2d PUBLIC packoracle_core)  # certify2d uses no nest2d symbol (nm-checked, issue #8)
target_link_libraries(packoracle_3d PUBLIC packoracle_core)

# --- command-line tool -------------------------------------------------------------------------
file(GLOB PACKORACLE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(packoracle ${PACKORACLE_CLI_SOURCES})
target_include_directories(packoracle PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(packoracle PRIVATE packoracle_core packoracle_nest2d packoracle_certify2d packoracle_3d CLI11::CLI11)

# --- build parts that add targets or install rules (see cmake/pre above) ------------------------
file(GLOB PACKORACLE_POST_PARTS ${CMAKE_SOURCE_DIR}/cmake/post/*.cmake)
list(SORT PACKORACLE_POST_PARTS)
foreach(part ${PACKORACLE_POST_PARTS})
  include(${part})
endforeach()

# --- tests ---------------------------------------------------------------------------------------
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# --- benchmarks (built on demand: cmake --build build --target benchmarks) ----------------------
if(EXISTS ${CMAKE_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
