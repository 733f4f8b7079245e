# `cmake --install BUILD --prefix P`: the public headers under P/include/psoplan/, the three
# libraries, the psoplan executable in P/bin, and the CMake package psoplan (psoplanConfig.cmake,
# psoplanConfigVersion.cmake) exporting psoplan::psoplan, psoplan::geometry, psoplan::planner
# and psoplan::io. Headers not listed here are internal (planners, predicates, the validator's
# problem type): a consumer never sees them.
include(CMakePackageConfigHelpers)

set(PSOPLAN_PUBLIC_HEADERS
  geometry/include/psoplan/geometry/configuration_space.h
  geometry/include/psoplan/geometry/errors.h
  geometry/include/psoplan/geometry/primitives.h
  geometry/include/psoplan/geometry/validation.h
  geometry/include/psoplan/geometry/fnv1a.h
  geometry/include/psoplan/geometry/world.h
  planner/include/psoplan/planner/grid_lines.h
  planner/include/psoplan/planner/parameters.h
  planner/include/psoplan/planner/solve.h
  planner/include/psoplan/planner/swarm_trace.h
  io/include/psoplan/psoplan.h
  io/include/psoplan/io/batch_input.h
  io/include/psoplan/io/errors.h
  io/include/psoplan/io/files.h
  io/include/psoplan/io/geojson.h
  io/include/psoplan/io/obstacle_file.h
  io/include/psoplan/io/prepared_world.h
  io/include/psoplan/io/report.h
  io/include/psoplan/io/svg.h
  io/include/psoplan/io/wkt.h
  io/include/psoplan/io/world_io.h)
foreach(header ${PSOPLAN_PUBLIC_HEADERS})
  string(REGEX REPLACE "^[a-z]+/include/" "" relative ${header})
  get_filename_component(folder ${relative} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/include/psoplan/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psoplan)

set_target_properties(psoplan_geometry PROPERTIES EXPORT_NAME geometry)
set_target_properties(psoplan_planner PROPERTIES EXPORT_NAME planner)
set_target_properties(psoplan_io PROPERTIES EXPORT_NAME io)
install(TARGETS psoplan_geometry psoplan_planner psoplan_io psoplan_all EXPORT psoplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS psoplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/psoplan)
install(EXPORT psoplanTargets NAMESPACE psoplan:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/psoplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/psoplanConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psoplanConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/psoplanConfig.cmake ${PROJECT_BINARY_DIR}/psoplanConfigVersion.cmake
        DESTINATION ${config_dir})
