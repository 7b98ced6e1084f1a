# Machine-checked lemmas (issue #5; docs/proofs.md). Included from tests/CMakeLists.txt.
# Every smt/*.smt2 is run by z3 AND cvc5, every coq/*.v is compiled by coqc, through
# run_proofs.sh (time limit PROOF_TIMEOUT, default 60 s per run). The selftest/ files are
# deliberately wrong: the driver must fail on them (WILL_FAIL), and fail for the stated reason.
# A missing solver ("... not found (scripts/setup installs ...)") is reported as Skipped, not as
# passed or failed (issue #14); .ci/run fails on any skip.
set(PROOFS_SKIP_REGEX "not found \\(scripts/setup installs")
set(PROOFS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PROOFS_DRIVER bash ${PROOFS_DIR}/run_proofs.sh)

file(GLOB proofs_smt CONFIGURE_DEPENDS ${PROOFS_DIR}/smt/*.smt2)
file(GLOB proofs_coq CONFIGURE_DEPENDS ${PROOFS_DIR}/coq/*.v)
file(GLOB proofs_selftest_smt CONFIGURE_DEPENDS ${PROOFS_DIR}/selftest/*.smt2)
file(GLOB proofs_selftest_coq CONFIGURE_DEPENDS ${PROOFS_DIR}/selftest/*.v)

foreach(f ${proofs_smt})
  get_filename_component(name ${f} NAME_WE)
  foreach(solver z3 cvc5)
    add_test(NAME proofs.smt.${name}.${solver} COMMAND ${PROOFS_DRIVER} smt ${solver} ${f})
    set_tests_properties(proofs.smt.${name}.${solver} PROPERTIES TIMEOUT 120 LABELS proofs
                         PASS_REGULAR_EXPRESSION "PROVED: ${name}.smt2 by ${solver}"
                         SKIP_REGULAR_EXPRESSION "${PROOFS_SKIP_REGEX}")
  endforeach()
endforeach()

foreach(f ${proofs_coq})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME proofs.coq.${name} COMMAND ${PROOFS_DRIVER} coq ${f})
  set_tests_properties(proofs.coq.${name} PROPERTIES TIMEOUT 120 LABELS proofs
                       SKIP_REGULAR_EXPRESSION "${PROOFS_SKIP_REGEX}")
endforeach()

# Negative self-tests: each file states its expected failure in a "selftest-reason:" line.
function(proofs_selftest test_name file)
  file(STRINGS ${file} reason_line REGEX "selftest-reason:")
  string(REGEX REPLACE ".*selftest-reason: *" "" reason "${reason_line}")
  string(REGEX REPLACE " *\\*\\) *$" "" reason "${reason}")
  add_test(NAME ${test_name} COMMAND ${PROOFS_DRIVER} ${ARGN} ${file})
  set_tests_properties(${test_name} PROPERTIES WILL_FAIL TRUE TIMEOUT 120 LABELS proofs
                       SKIP_REGULAR_EXPRESSION "${PROOFS_SKIP_REGEX}")
  add_test(NAME ${test_name}.reason COMMAND ${PROOFS_DRIVER} ${ARGN} ${file})
  set_tests_properties(${test_name}.reason PROPERTIES TIMEOUT 120 LABELS proofs
                       PASS_REGULAR_EXPRESSION "PROOF FAILED: ${reason}"
                       SKIP_REGULAR_EXPRESSION "${PROOFS_SKIP_REGEX}")
endfunction()
foreach(f ${proofs_selftest_smt})
  get_filename_component(name ${f} NAME_WE)
  foreach(solver z3 cvc5)
    proofs_selftest(proofs.selftest.${name}.${solver} ${f} smt ${solver})
  endforeach()
endforeach()
foreach(f ${proofs_selftest_coq})
  get_filename_component(name ${f} NAME_WE)
  proofs_selftest(proofs.selftest.${name} ${f} coq)
endforeach()
