find_package(Catch2 2.13 REQUIRED)
find_package(rapidcheck REQUIRED)

# One Catch2 executable; unit, property and corpus tests are selected by tag.
file(GLOB PACKORACLE_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/properties/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*.cpp)
add_executable(packoracle_tests ${PACKORACLE_TEST_SOURCES})
target_include_directories(packoracle_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(packoracle_tests PRIVATE packoracle_lib Catch2::Catch2 rapidcheck)
target_compile_definitions(packoracle_tests PRIVATE
  PACKORACLE_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  PACKORACLE_DATA_DEFAULT="${PACKORACLE_DATA_DEFAULT}")

add_test(NAME unit COMMAND packoracle_tests "~[property]~[corpus]")
# Property tests: fixed seed, printed by the runner (tests/unit/main.cpp) and by RapidCheck on failure.
add_test(NAME properties COMMAND packoracle_tests "[property]")
set_tests_properties(properties PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=200 verbose_progress=0")
add_test(NAME corpus COMMAND packoracle_tests "[corpus]")
set_tests_properties(corpus PROPERTIES ENVIRONMENT "PACKORACLE_DATA_DEFAULT=${PACKORACLE_DATA_DEFAULT}")

# CLI tests: the installed-binary contract (exit codes, output documents, error messages).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:packoracle>
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
