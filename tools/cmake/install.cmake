# `cmake --install BUILD --prefix P`: the public headers under P/include/psoplan/ (every header
# under a library's include/ and the top-level include/, and the generated version.h), the five
# libraries, the psoplan executable in P/bin, and the CMake package psoplan (psoplanConfig.cmake,
# psoplanConfigVersion.cmake) exporting psoplan::psoplan, psoplan::geometry, psoplan::planner,
# psoplan::io, psoplan::figures and psoplan::batch. Internal headers live under each library's
# src/: a consumer never sees them.
include(CMakePackageConfigHelpers)

foreach(folder geometry/include planner/include io/include figures/include batch/include include)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/include/psoplan/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psoplan)

set_target_properties(psoplan_geometry PROPERTIES EXPORT_NAME geometry)
set_target_properties(psoplan_planner PROPERTIES EXPORT_NAME planner)
set_target_properties(psoplan_io PROPERTIES EXPORT_NAME io)
set_target_properties(psoplan_figures PROPERTIES EXPORT_NAME figures)
set_target_properties(psoplan_batch PROPERTIES EXPORT_NAME batch)
install(TARGETS psoplan_geometry psoplan_planner psoplan_io psoplan_figures psoplan_batch psoplan_all EXPORT psoplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS psoplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/psoplan)
install(EXPORT psoplanTargets NAMESPACE psoplan:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/psoplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/psoplanConfig.cmake INSTALL_DESTINATION ${config_dir})
# the rule is CMake's SameMinorVersion; psoplanConfigVersion.cmake applies it and, when it refuses
# a request (a program written for 0.3 asking this 0.4), says what to read
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psoplanConfigVersionRule.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
configure_file(${PROJECT_SOURCE_DIR}/tools/cmake/psoplanConfigVersion.cmake.in
               ${PROJECT_BINARY_DIR}/psoplanConfigVersion.cmake @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/psoplanConfig.cmake ${PROJECT_BINARY_DIR}/psoplanConfigVersion.cmake
              ${PROJECT_BINARY_DIR}/psoplanConfigVersionRule.cmake
        DESTINATION ${config_dir})
