# Issue #9 "typed results first": no kernel (src/{core,geom2d,nest2d,certify2d,geom3d,pack3d}, the
# kernel headers of include/packoracle) includes the JSON layer; readers/writers live in src/io.
if(BUILD_TESTING)
  add_test(NAME layering.no_json_in_kernels
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/layering/no_json_in_kernels.sh ${CMAKE_SOURCE_DIR})
endif()
