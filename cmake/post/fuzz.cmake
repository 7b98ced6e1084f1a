# Issue #13: libFuzzer harnesses (PACKORACLE_FUZZ=ON, clang) and the main build's tests that run the
# sanitizer + fuzz build directory (docs/robustness.md). The main build only registers tests here.
set(PACKORACLE_FUZZ_TARGETS
  number shape_json layout_packoracle layout_jagua layout_frahan
  mesh_obj mesh_ply mesh_off mesh_stl_ascii mesh_stl_binary scene_json
  nfp ifp feasible certify mesh_check certify3d)

if(PACKORACLE_FUZZ)
  add_library(packoracle_fuzz_common OBJECT ${CMAKE_SOURCE_DIR}/fuzz/fuzz_common.cpp)
  target_include_directories(packoracle_fuzz_common PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(packoracle_fuzz_common PRIVATE packoracle_core)
  foreach(t ${PACKORACLE_FUZZ_TARGETS})
    add_executable(fuzz_${t} ${CMAKE_SOURCE_DIR}/fuzz/${t}.cpp $<TARGET_OBJECTS:packoracle_fuzz_common>)
    target_include_directories(fuzz_${t} PRIVATE ${CMAKE_SOURCE_DIR})
    target_link_libraries(fuzz_${t} PRIVATE packoracle_core packoracle_nest2d packoracle_certify2d packoracle_3d)
    target_compile_definitions(fuzz_${t} PRIVATE PACKORACLE_FIXTURES="${CMAKE_SOURCE_DIR}/tests/fixtures")
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
  list(TRANSFORM PACKORACLE_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_exes)
  add_custom_target(fuzzers DEPENDS ${fuzz_exes})
endif()

# In the main build (options OFF): sanitize.* and fuzz.* run the executables of PACKORACLE_SAN_DIR.
# Without that directory they print SKIP and exit 77 (CTest: Skipped; .ci/run fails on skips, and
# scripts/setup.d/50-sanitize-fuzz.sh builds it in CI).
if(BUILD_TESTING AND NOT PACKORACLE_SANITIZE AND NOT PACKORACLE_FUZZ)
  set(PACKORACLE_SAN_DIR "${CMAKE_SOURCE_DIR}/build-san" CACHE PATH "the ASan+UBSan+libFuzzer build directory")
  set(PACKORACLE_FUZZ_SECONDS 4 CACHE STRING "fuzzing time per target in fuzz.<target> (after the corpus replay)")
  set(run ${CMAKE_SOURCE_DIR}/fuzz/run_sanitized.sh)
  foreach(layer core nest2d certify2d geom3d)
    add_test(NAME sanitize.${layer}.unit COMMAND bash ${run} ${PACKORACLE_SAN_DIR} exe
             tests/packoracle_tests_${layer} "~[property]~[corpus]~[.]")  # ~[.]: an exclusion-only filter would also select hidden tests (the soak)
    # fixed seed, 15 cases instead of 200: ASan+UBSan makes CGAL-heavy cases ~5-20x slower (nest2d took
    # 910 s for 50 cases on the loaded machine; docs/robustness.md)
    add_test(NAME sanitize.${layer}.properties COMMAND bash ${run} ${PACKORACLE_SAN_DIR} exe
             tests/packoracle_tests_${layer} "[property]")
    set_tests_properties(sanitize.${layer}.properties PROPERTIES
                         ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=15 verbose_progress=0")
    set_tests_properties(sanitize.${layer}.unit sanitize.${layer}.properties PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  # one test per CLI case file (sanitize.cli.<case>), so CTest -j2 runs them side by side
  file(GLOB cli_cases CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cli/*.case.sh)
  foreach(f ${cli_cases})
    get_filename_component(c ${f} NAME)
    string(REPLACE ".case.sh" "" c ${c})
    add_test(NAME sanitize.cli.${c} COMMAND bash ${run} ${PACKORACLE_SAN_DIR} cli
             ${CMAKE_SOURCE_DIR}/tests/cli/run_cli_tests.sh ${CMAKE_SOURCE_DIR}/tests/fixtures)
    set_tests_properties(sanitize.cli.${c} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "PACKORACLE_CLI_CASES=${c}")
  endforeach()
  foreach(t ${PACKORACLE_FUZZ_TARGETS})
    add_test(NAME fuzz.${t} COMMAND bash ${run} ${PACKORACLE_SAN_DIR} fuzz ${t}
             ${CMAKE_SOURCE_DIR}/fuzz ${PACKORACLE_FUZZ_SECONDS})
    set_tests_properties(fuzz.${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
