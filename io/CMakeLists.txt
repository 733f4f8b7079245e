# io: the file formats: scenarios, polygon and GeoJSON files, WKT, JSON reports, prepared worlds.
add_library(psoplan_io
  src/files.cpp
  src/output_file.cpp
  src/wkt.cpp
  src/geojson.cpp
  src/scenario.cpp
  src/report.cpp
  src/batch_input.cpp
  src/obstacle_file.cpp
  src/suggest.cpp
  src/world_io.cpp
  src/prepared_world.cpp)
target_include_directories(psoplan_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(psoplan_io PRIVATE src)
target_link_libraries(psoplan_io PUBLIC psoplan_geometry psoplan_planner
                      PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:psoplan_geometry_internal>
                              $<BUILD_INTERFACE:psoplan_planner_internal>)
add_library(psoplan_io_internal INTERFACE)
target_include_directories(psoplan_io_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
