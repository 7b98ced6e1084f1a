find_package(Catch2 2.13 REQUIRED)
find_package(rapidcheck REQUIRED)

# One Catch2 executable per layer (tests/<layer>/*.cpp); unit, property and corpus tests are
# selected by tag: [property] RapidCheck properties (fixed seed, printed by tests/main.cpp),
# [corpus] tests on ../shared/data (skip with a message when PACKORACLE_DATA is absent).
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
  add_test(NAME ${layer}.unit COMMAND ${exe} "~[property]~[corpus]")
  add_test(NAME ${layer}.properties COMMAND ${exe} "[property]")
  set_tests_properties(${layer}.properties PROPERTIES ENVIRONMENT "${PACKORACLE_RC_PARAMS}")
  add_test(NAME ${layer}.corpus COMMAND ${exe} "[corpus]")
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
