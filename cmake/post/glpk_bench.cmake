# The GLPK float peer of the exact stability LP (issue #10; benchmarks/bench_settle_stability.cpp),
# benchmarks only and optional (without GLPK the benchmark runs the exact part only). Deferred: the
# benchmark target is made by benchmarks/CMakeLists.txt, after this file.
find_library(GLPK_LIB glpk)
function(packoracle_link_glpk_bench)
  if(TARGET bench_settle_stability AND GLPK_LIB)
    target_link_libraries(bench_settle_stability PRIVATE ${GLPK_LIB})
    target_compile_definitions(bench_settle_stability PRIVATE PACKORACLE_HAVE_GLPK)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL packoracle_link_glpk_bench)
