# cli: the psoplan executable.
add_executable(psoplan main.cpp commands.cpp batch_command.cpp)
target_link_libraries(psoplan PRIVATE psoplan_batch psoplan_io psoplan_planner psoplan_geometry CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
