# bench: programs that measure and print tables. Never run as tests.
add_executable(paper_bench paper_bench.cpp)
target_compile_definitions(paper_bench PRIVATE PSOPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(paper_bench PRIVATE psoplan_io psoplan_planner psoplan_geometry)
