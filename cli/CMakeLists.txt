# cli: the psoplan executable, built against the public headers only (psoplan::psoplan; the
# package test checks that every psoplan/ header it includes is installed).
add_executable(psoplan main.cpp commands.cpp batch_command.cpp)
target_link_libraries(psoplan PRIVATE psoplan::psoplan CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
