# Soak test (issue #13, docs/robustness.md "Soak"): the certify --batch path over the whole shared
# corpus, 10 passes in one process; memory after pass 1 must stay flat. Hidden tag [.soak], so the
# unit and corpus runs of packoracle_tests_certify2d do not include it.
if(BUILD_TESTING)
  add_test(NAME certify2d.soak COMMAND $<TARGET_FILE:packoracle_tests_certify2d> "[soak]")
  set_tests_properties(certify2d.soak PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500)
endif()
