# Determinism check (issue #13, docs/robustness.md "Determinism"): every CLI fixture invocation of
# tests/cli/*.case.sh is byte-identical across two runs and across --jobs 1/2; the selftest shows
# the check fails on a binary whose output varies.
if(BUILD_TESTING)
  add_test(NAME cli.determinism COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/determinism.sh $<TARGET_FILE:packoracle>
           ${CMAKE_SOURCE_DIR}/tests/fixtures)
  add_test(NAME cli.determinism_selftest COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/determinism.sh --selftest
           $<TARGET_FILE:packoracle> ${CMAKE_SOURCE_DIR}/tests/fixtures)
  set_tests_properties(cli.determinism cli.determinism_selftest PROPERTIES ENVIRONMENT
                       "PACKORACLE_DATA=${PACKORACLE_DATA_DEFAULT}")
endif()
