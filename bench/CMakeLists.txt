# bench: programs that measure and print tables. Never run as tests. They may use internals
# (psoplan_internal: the planners, the C-space's corners).
add_library(psoplan_bench_scenes STATIC scene_generator.cpp)
target_link_libraries(psoplan_bench_scenes PUBLIC psoplan::psoplan psoplan_internal)

add_executable(paper_bench paper_bench.cpp)
target_compile_definitions(paper_bench PRIVATE PSOPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(paper_bench PRIVATE psoplan_bench_scenes)

add_executable(optimal_bench optimal_bench.cpp)
target_compile_definitions(optimal_bench PRIVATE PSOPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(optimal_bench PRIVATE psoplan_bench_scenes)

# OMPL (Debian libompl-dev) is optional and linked only here: `tools/setup.sh bench` installs it.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATHS /usr/include/ompl-1.5 /usr/local/include/ompl-1.5)
find_library(OMPL_LIBRARY ompl)
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3)
if(OMPL_INCLUDE_DIR AND OMPL_LIBRARY AND EIGEN3_INCLUDE_DIR)
  message(STATUS "OMPL found: optimal_bench compares against RRT* and BIT*")
  target_sources(optimal_bench PRIVATE ompl_runner.cpp)
  target_include_directories(optimal_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIR} ${EIGEN3_INCLUDE_DIR})
  target_compile_definitions(optimal_bench PRIVATE PSOPLAN_WITH_OMPL)
  target_link_libraries(optimal_bench PRIVATE ${OMPL_LIBRARY})
else()
  message(STATUS "OMPL not found: optimal_bench runs without RRT*/BIT*")
endif()

add_executable(scale_bench scale_bench.cpp)
target_link_libraries(scale_bench PRIVATE psoplan::psoplan psoplan_internal)

add_executable(map_bench map_bench.cpp)
target_link_libraries(map_bench PRIVATE psoplan::psoplan psoplan_internal)

# map_queries: the installed API alone (bench/map_queries.sh builds it against an older commit too)
add_executable(map_queries map_queries.cpp)
target_link_libraries(map_queries PRIVATE psoplan::psoplan)

add_executable(moving_bench moving_bench.cpp)
target_link_libraries(moving_bench PRIVATE psoplan::psoplan psoplan_internal)

# lattice_reference: a brute-force space-time lattice, every edge exact (issue 34's best-known arrival)
add_executable(lattice_reference lattice_reference.cpp)
target_link_libraries(lattice_reference PRIVATE psoplan::psoplan psoplan_internal)
