# issue #8: the exact nester (src/nest2d/nest*.cpp) certifies every result in-process, so the nest2d
# layer links the certify2d layer (a cycle between two static libraries, which CMake allows).
target_link_libraries(packoracle_nest2d PUBLIC packoracle_certify2d)
