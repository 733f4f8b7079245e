# geometry: obstacles, the exact configuration space and the exact path validator.
# CGAL stays inside src/; the public headers under include/ are plain C++. Internal headers are
# under src/psoplan/geometry/ (see the top-level CMakeLists.txt).
add_library(psoplan_geometry
  src/polygon_validity.cpp
  src/disk_polygon.cpp
  src/convex_cells.cpp
  src/cspace_union.cpp
  src/disk_cspace.cpp
  src/configuration_space.cpp
  src/disk_circles.cpp
  src/margin_escape.cpp
  src/arc.cpp
  src/exact_distance.cpp
  src/polyline_judge.cpp
  src/curve_judge.cpp
  src/piece_clearance.cpp
  src/violation_message.cpp
  src/predicates.cpp
  src/motion.cpp
  src/timed_validator.cpp
  src/contact_times.cpp
  src/departures.cpp
  src/world.cpp
  src/separation.cpp
  src/trapped_start.cpp)
target_include_directories(psoplan_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE src)
target_link_libraries(psoplan_geometry PRIVATE CGAL::CGAL)
# the internal headers, for the libraries built on this one (privately) and the tests
add_library(psoplan_geometry_internal INTERFACE)
target_include_directories(psoplan_geometry_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
