cmake_minimum_required(VERSION 3.16)
project(packoracle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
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

# --- libraries -------------------------------------------------------------------------------
# Sources are picked up by layer. Files named *_cgal.cpp are the few CGAL-heavy translation units
# (each costs ~30–90 s and 1–3 GB to compile); everything else is plain C++ over GMP.
file(GLOB_RECURSE PACKORACLE_ALL_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/geom2d/*.cpp
     ${CMAKE_SOURCE_DIR}/src/nest2d/*.cpp ${CMAKE_SOURCE_DIR}/src/certify2d/*.cpp
     ${CMAKE_SOURCE_DIR}/src/geom3d/*.cpp ${CMAKE_SOURCE_DIR}/src/pack3d/*.cpp
     ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
set(PACKORACLE_CGAL_SOURCES ${PACKORACLE_ALL_SOURCES})
list(FILTER PACKORACLE_CGAL_SOURCES INCLUDE REGEX "_cgal\\.cpp$")
set(PACKORACLE_PLAIN_SOURCES ${PACKORACLE_ALL_SOURCES})
list(FILTER PACKORACLE_PLAIN_SOURCES EXCLUDE REGEX "_cgal\\.cpp$")

add_library(packoracle_lib STATIC ${PACKORACLE_PLAIN_SOURCES} ${PACKORACLE_CGAL_SOURCES})
target_include_directories(packoracle_lib PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(packoracle_lib
  PUBLIC nlohmann_json::nlohmann_json PkgConfig::GMPXX PkgConfig::MPFR Threads::Threads
  PRIVATE CGAL::CGAL)
target_compile_definitions(packoracle_lib PUBLIC PACKORACLE_VERSION="${PROJECT_VERSION}")
target_compile_options(packoracle_lib PRIVATE -Wall -Wextra -Wno-unused-parameter)

# --- command-line tool -------------------------------------------------------------------------
file(GLOB PACKORACLE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(packoracle ${PACKORACLE_CLI_SOURCES})
target_include_directories(packoracle PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(packoracle PRIVATE packoracle_lib CLI11::CLI11)

# --- tests ---------------------------------------------------------------------------------------
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# --- benchmarks (built on demand: cmake --build build --target benchmarks) ----------------------
if(EXISTS ${CMAKE_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
