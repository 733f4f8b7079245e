# psoplan's C++ examples: a separate project built against the INSTALLED package, as any
# program that uses psoplan would be:
#   cmake --install build --prefix P
#   cmake -S examples/cpp -B build-examples -DCMAKE_PREFIX_PATH=P && cmake --build build-examples
cmake_minimum_required(VERSION 3.18)
project(psoplan_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(psoplan 0.4 REQUIRED)
add_compile_options(-Wall -Wextra -Werror)

foreach(example plan_scenario validate_path many_threads draw_plan batch_queries moving_obstacles)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE psoplan::psoplan)
endforeach()

# Every installed public header compiles on its own (one translation unit each), with the
# warnings as errors, seeing nothing but the installed include folder.
get_target_property(psoplan_include psoplan::geometry INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE public_headers RELATIVE ${psoplan_include} ${psoplan_include}/psoplan/*.h)
set(header_units)
foreach(header ${public_headers})
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/headers/${unit}.cpp)
  file(WRITE ${file} "#include <${header}>\n#include <${header}>  // include guard\n")
  list(APPEND header_units ${file})
endforeach()
add_library(header_check OBJECT ${header_units})
target_link_libraries(header_check PRIVATE psoplan::psoplan)
