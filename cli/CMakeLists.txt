# cli: the psoplan executable.
add_executable(psoplan main.cpp commands.cpp ${PROJECT_SOURCE_DIR}/batch/src/batch.cpp)
target_include_directories(psoplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(psoplan PRIVATE psoplan_io psoplan_planner psoplan_geometry CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
