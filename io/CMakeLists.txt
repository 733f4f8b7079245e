# io: reading scenarios, polygon files and paths; writing WKT, SVG figures and JSON reports.
add_library(psoplan_io
  src/files.cpp
  src/wkt.cpp
  src/geojson.cpp
  src/scenario.cpp
  src/svg.cpp
  src/convergence_svg.cpp
  src/swarm_svg.cpp
  src/report.cpp
  src/batch_input.cpp
  src/obstacle_file.cpp
  src/suggest.cpp
  src/world_io.cpp
  src/prepared_world.cpp)
target_include_directories(psoplan_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(psoplan_io PUBLIC psoplan_geometry psoplan_planner PRIVATE nlohmann_json::nlohmann_json)
# psoplan/version.h, generated from the project's version
configure_file(include/psoplan/version.h.in ${PROJECT_BINARY_DIR}/include/psoplan/version.h @ONLY)
target_include_directories(psoplan_io PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
