# Issue #13 "Sanitizers" and "Fuzz targets": build options (docs/robustness.md). Both OFF by default,
# so the main (gcc) build is unchanged. CI configures one extra directory, build-san, with clang-14 and
# both ON (scripts/setup.d/50-sanitize-fuzz.sh); the main build's sanitize.* and fuzz.* tests run it.
option(PACKORACLE_SANITIZE "ASan + UBSan build of the libraries, the CLI and the tests" OFF)
option(PACKORACLE_FUZZ "libFuzzer targets in fuzz/ (needs clang)" OFF)

if(PACKORACLE_SANITIZE OR PACKORACLE_FUZZ)
  # -O1: CGAL code under ASan at -O0 is too slow to test; line tables give symbolised reports.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG -gline-tables-only")
  add_compile_options(-fno-omit-frame-pointer)
endif()
if(PACKORACLE_SANITIZE)
  # Every UB check is fatal (no recovery), so a report cannot pass unnoticed.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # ... except the vptr check in the CGAL translation units (src/*/*_cgal.cpp): CGAL 5.5's
  # Arrangement_2 machinery (Booleans, Minkowski sums, surface sweep) static_casts its DCEL records
  # to derived handle types, which -fsanitize=vptr reports inside CGAL headers; that is CGAL's
  # design, not a packoracle bug (docs/robustness.md). All other checks stay on there too.
  file(GLOB PACKORACLE_CGAL_SOURCES ${CMAKE_SOURCE_DIR}/src/*/*_cgal.cpp)
  set_source_files_properties(${PACKORACLE_CGAL_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
if(PACKORACLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PACKORACLE_FUZZ=ON needs clang (libFuzzer): CXX=clang++-14")
  endif()
  # Coverage instrumentation for every object; only the harnesses link libFuzzer (-fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()
