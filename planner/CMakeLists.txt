# planner: how we search the configuration space. Knows nothing of files or formats.
# search/: the graphs a search walks and their caches, and the searches over them (internal
# headers under search/psoplan/search/); src/: the planners built on them.
add_library(psoplan_planner
  search/graphs.cpp
  search/corner_graph.cpp
  search/tangent_graph.cpp
  search/disk_route.cpp
  search/unsafe_times.cpp
  search/waiting_places.cpp
  src/grid_lines.cpp
  src/swarm_optimizer.cpp
  src/paper_planner.cpp
  src/line_feasibility.cpp
  src/visibility_planner.cpp
  src/pso_planner.cpp
  src/guide_grid.cpp
  src/timed_pso.cpp
  src/margin_escape_plan.cpp
  src/sipp_planner.cpp
  src/registry.cpp
  src/solve.cpp)
target_include_directories(psoplan_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(psoplan_planner PRIVATE src search)
target_link_libraries(psoplan_planner PUBLIC psoplan_geometry PRIVATE $<BUILD_INTERFACE:psoplan_geometry_internal>)
add_library(psoplan_planner_internal INTERFACE)
target_include_directories(psoplan_planner_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/search)
