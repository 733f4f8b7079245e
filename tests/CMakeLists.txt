add_executable(psoplan_tests tests_main.cpp)
target_link_libraries(psoplan_tests PRIVATE psoplan_io Catch2::Catch2)
