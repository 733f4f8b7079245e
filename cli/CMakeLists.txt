# cli: the psoplan executable, built against the public headers only (psoplan::psoplan; the
# package test checks that every psoplan/ header it includes is installed).
add_executable(psoplan main.cpp commands.cpp batch.cpp)
target_link_libraries(psoplan PRIVATE psoplan::psoplan CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# Until the batch engine is its own library (batch/, issue 23), batch.cpp alone still reaches two
# internals: Fnv1a64 (psoplan/geometry/fnv1a.h) and same_file (psoplan/io/same_file.h).
set_source_files_properties(batch.cpp PROPERTIES
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/geometry/src;${PROJECT_SOURCE_DIR}/io/src"
  COMPILE_OPTIONS "-include;psoplan/io/same_file.h")
