# issue #8: the exact nester (src/nest2d/nest*.cpp) certifies every result in-process, so the nest2d
# layer links the certify2d layer. certify2d needs nothing from nest2d (no undefined symbol of
# libpackoracle_certify2d.a is defined in libpackoracle_nest2d.a), so there is no cycle:
# nest2d -> certify2d -> core.
target_link_libraries(packoracle_nest2d PUBLIC packoracle_certify2d)
