# batch: many scenarios and queries on worker threads into one results folder (resume, shards,
# merge, summaries); the engine of `psoplan batch` / `merge` and of psoplan.batch in Python.
add_library(psoplan_batch src/batch.cpp src/batch_record.cpp src/merge.cpp src/results_lines.cpp)
target_include_directories(psoplan_batch PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# the generated psoplan/version.h (the results' psoplan_version); without it a machine that had
# psoplan installed in /usr/local found the installed one, and a fresh one failed to build
target_include_directories(psoplan_batch PRIVATE ${PROJECT_BINARY_DIR}/include)
# Private: internals of the libraries below (Fnv1a64 for the hashes, same_file, output_file.h).
target_link_libraries(psoplan_batch PUBLIC psoplan_figures psoplan_io psoplan_planner psoplan_geometry
                      PRIVATE $<BUILD_INTERFACE:psoplan_geometry_internal> $<BUILD_INTERFACE:psoplan_io_internal>
                              nlohmann_json::nlohmann_json Threads::Threads)
