# figures: SVG figures for print: the world and its paths, convergence plots, the swarm at work.
# Built on geometry and planner (a figure draws a World, its paths, grid lines and swarm traces)
# and io (its InputError); io never depends on it.
add_library(psoplan_figures
  src/svg.cpp
  src/convergence_svg.cpp
  src/swarm_svg.cpp
  src/motion_svg.cpp
  src/svg_drawing.cpp
  src/motion_marks.cpp)
target_include_directories(psoplan_figures PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                           PRIVATE src)
target_link_libraries(psoplan_figures PUBLIC psoplan_io psoplan_planner psoplan_geometry
                      PRIVATE $<BUILD_INTERFACE:psoplan_geometry_internal>)
add_library(psoplan_figures_internal INTERFACE)
target_include_directories(psoplan_figures_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
