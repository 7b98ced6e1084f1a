find_package(Catch2 2.13 REQUIRED)
find_package(rapidcheck REQUIRED)

# One Catch2 executable per layer (tests/<layer>/*.cpp); unit, property and corpus tests are
# selected by tag: [property] RapidCheck properties (fixed seed, printed by tests/main.cpp),
# [corpus] tests on ../shared/data. A test without its data or solver calls PACKORACLE_SKIP
# (tests/test_support.hpp): "SKIP: reason" and exit 77, which CTest reports as Skipped (not
# passed); .ci/run fails on any skip. <layer>.properties_fresh reruns the properties with a seed
# drawn at run time (printed as RC_PARAMS=...), so new cases are tried on every run (issue #14).
add_library(packoracle_test_main OBJECT main.cpp)
target_link_libraries(packoracle_test_main PUBLIC Catch2::Catch2)

set(PACKORACLE_RC_PARAMS "RC_PARAMS=seed=20261213 max_success=200 verbose_progress=0")
function(packoracle_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(exe packoracle_tests_${layer})
  add_executable(${exe} ${sources} $<TARGET_OBJECTS:packoracle_test_main>)
  target_include_directories(${exe} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${ARGN} Catch2::Catch2 rapidcheck)
  target_compile_definitions(${exe} PRIVATE
    PACKORACLE_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    PACKORACLE_DATA_DEFAULT="${PACKORACLE_DATA_DEFAULT}"
    PACKORACLE_CLI="$<TARGET_FILE:packoracle>")
  add_test(NAME ${layer}.unit COMMAND ${exe} "~[property]~[corpus]~[.]")  # ~[.]: else the hidden soak runs too
  add_test(NAME ${layer}.properties COMMAND ${exe} "[property]")
  set_tests_properties(${layer}.properties PROPERTIES ENVIRONMENT "${PACKORACLE_RC_PARAMS}")
  add_test(NAME ${layer}.corpus COMMAND ${exe} "[corpus]")
  # .ci/run draws PACKORACLE_FRESH_SEED and prints it before the tests, so every CI log names it.
  add_test(NAME ${layer}.properties_fresh COMMAND /bin/sh -c
    "RC_PARAMS=\"seed=\${PACKORACLE_FRESH_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')} max_success=200 verbose_progress=0\" exec \"$0\" '[property]'"
    $<TARGET_FILE:${exe}>)
  set_tests_properties(${layer}.unit ${layer}.properties ${layer}.corpus ${layer}.properties_fresh
                       PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

packoracle_tests(core packoracle_core)
packoracle_tests(nest2d packoracle_nest2d)
packoracle_tests(certify2d packoracle_certify2d)
packoracle_tests(geom3d packoracle_3d)

# CLI tests: the command-line contract (exit codes, output documents, error messages).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:packoracle>
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# Machine-checked lemmas (issue #5), when proofs/CMakeLists.txt exists.
if(EXISTS ${CMAKE_SOURCE_DIR}/proofs/CMakeLists.txt)
  add_subdirectory(${CMAKE_SOURCE_DIR}/proofs ${CMAKE_BINARY_DIR}/proofs)
endif()
