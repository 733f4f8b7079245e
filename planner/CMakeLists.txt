# planner: how we search the configuration space. Knows nothing of files or formats.
add_library(psoplan_planner
  src/grid_lines.cpp
  src/swarm_optimizer.cpp
  src/paper_planner.cpp
  src/line_feasibility.cpp
  src/visibility_planner.cpp
  src/disk_route.cpp
  src/pso_planner.cpp
  src/guide_grid.cpp
  src/timed_pso.cpp
  src/margin_escape_plan.cpp
  src/sipp_planner.cpp
  src/unsafe_times.cpp
  src/registry.cpp
  src/solve.cpp)
target_include_directories(psoplan_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(psoplan_planner PRIVATE src)
target_link_libraries(psoplan_planner PUBLIC psoplan_geometry PRIVATE $<BUILD_INTERFACE:psoplan_geometry_internal>)
add_library(psoplan_planner_internal INTERFACE)
target_include_directories(psoplan_planner_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
