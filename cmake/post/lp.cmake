# Exact LP solver of `packoracle stability` (issue #10): QSopt_ex (Debian libqsopt-ex-dev), used only
# by src/pack3d/lp_qsopt.cpp.
find_library(QSOPT_EX_LIB qsopt_ex REQUIRED)
target_link_libraries(packoracle_3d PUBLIC ${QSOPT_EX_LIB} gmp)
