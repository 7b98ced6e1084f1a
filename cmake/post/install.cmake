# Issue #9 "An installable C++ library": `cmake --install build --prefix P` installs the public
# headers (include/packoracle only), the static libraries, the CLI, a CMake package
# (find_package(packoracle 0.2) -> packoracle::core, ::nest2d, ::certify2d, ::3d and the umbrella
# packoracle::packoracle) and a pkg-config file packoracle.pc. Consumer test: tests/consumer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PACKORACLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/packoracle)
set(PACKORACLE_LAYERS packoracle_core packoracle_nest2d packoracle_certify2d packoracle_3d)

# Exported names: packoracle_core -> packoracle::core, ...; the same names as aliases in the build
# tree, so a project that add_subdirectory()s packoracle links the same way.
foreach(lib ${PACKORACLE_LAYERS})
  string(REPLACE "packoracle_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(packoracle::${short} ALIAS ${lib})
endforeach()
# The umbrella (the CLI executable owns the target name `packoracle`).
add_library(packoracle_all INTERFACE)
target_link_libraries(packoracle_all INTERFACE ${PACKORACLE_LAYERS})
set_target_properties(packoracle_all PROPERTIES EXPORT_NAME packoracle)
add_library(packoracle::packoracle ALIAS packoracle_all)

# (the include directory is each layer's $<INSTALL_INTERFACE:include>, CMakeLists.txt)
install(TARGETS ${PACKORACLE_LAYERS} packoracle_all EXPORT packoracleTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS packoracle RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/packoracle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT packoracleTargets NAMESPACE packoracle:: DESTINATION ${PACKORACLE_CMAKE_DIR})

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/templates/packoracleConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/packoracleConfig.cmake INSTALL_DESTINATION ${PACKORACLE_CMAKE_DIR})
# 0.x: a minor version may change the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/packoracleConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/packoracleConfig.cmake ${CMAKE_BINARY_DIR}/packoracleConfigVersion.cmake
        DESTINATION ${PACKORACLE_CMAKE_DIR})

# pkg-config: relocatable (prefix from the .pc file's own folder). Static libraries in dependency
# order; GMP/gmpxx, MPFR and nlohmann_json through Requires.
file(RELATIVE_PATH PACKORACLE_PC_TO_PREFIX /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${CMAKE_SOURCE_DIR}/cmake/templates/packoracle.pc.in ${CMAKE_BINARY_DIR}/packoracle.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/packoracle.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The consumer test: installs this build into a temporary prefix, builds tests/consumer against it
# with find_package and with pkg-config, runs both.
if(BUILD_TESTING)
  add_test(NAME library.consumer
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/consumer/run_consumer_test.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR}/tests/consumer ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
  set_tests_properties(library.consumer PROPERTIES TIMEOUT 600)
endif()
