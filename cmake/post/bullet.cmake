# The Bullet peer benchmark (issue #10; benchmarks/bench_bullet_settle.cpp), benchmarks only and
# optional: without Bullet the benchmark builds as a stub that says so (exit 77). The benchmark target
# is made by benchmarks/CMakeLists.txt (after this file), hence the deferred call.
pkg_check_modules(BULLET IMPORTED_TARGET bullet)
function(packoracle_link_bullet_bench)
  if(TARGET bench_bullet_settle AND BULLET_FOUND)
    target_link_libraries(bench_bullet_settle PRIVATE PkgConfig::BULLET)
    target_compile_definitions(bench_bullet_settle PRIVATE PACKORACLE_HAVE_BULLET)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL packoracle_link_bullet_bench)
