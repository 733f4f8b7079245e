cmake_minimum_required(VERSION 3.18)
project(psoplan VERSION 0.4.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PSOPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PSOPLAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PSOPLAN_BUILD_BENCH "Build the bench/ programs" ON)
option(PSOPLAN_FUZZ "Build the tests/fuzz targets with libFuzzer (clang; see tools/fuzz.sh)" OFF)
option(PSOPLAN_BUILD_PYTHON "Build the Python module (python/; pybind11, python3-dev)" OFF)

# CGAL's lazy-exact kernel needs a well-defined FPU rounding mode; keep floating-point
# semantics strict everywhere (no -ffast-math) because the filters rely on IEEE rounding.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# IEEE results are unchanged; sqrt no longer needs a call for errno, so loops of it vectorise.
add_compile_options(-fno-math-errno)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wshadow=local)  # clang's -Wshadow is broader and noisier on CGAL
endif()
if(PSOPLAN_SANITIZE)
  # vptr is left out: CGAL's arrangement iterators downcast their own base faces and vertices
  # (no data added), which UBSan's vptr check reports inside CGAL's headers (CGAL/cgal#9140).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 with ASan reports "may be used uninitialized" inside libstdc++'s std::pair as
    # instantiated by CGAL and Boost.Geometry; the Release build shows none. Not ours to fix.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

if(PSOPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PSOPLAN_FUZZ needs clang (CXX=clang++)")
  endif()
  # every library is instrumented for coverage; only the fuzz targets link libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Static libraries with position-independent code, so that a shared module (a Python
# extension, a plugin) can link them too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(geometry)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(figures)
add_subdirectory(batch)

# The API boundary is the folder a header sits in. Public headers: LIB/include/psoplan/LIB/*.h,
# plus the umbrella psoplan/psoplan.h here in include/ (and the generated psoplan/version.h);
# all of them and only them are installed. Internal headers: LIB/src/psoplan/LIB/*.h, reachable
# only through LIB's private include directory, or through the INTERFACE target
# psoplan_LIB_internal, which the libraries built on LIB link privately (never exported) and
# psoplan_internal gathers for tests, benches and fuzz targets. An internal header keeps the
# spelling a public one has ("psoplan/planner/pso_planner.h"): moving a header across the
# boundary changes no include line, and whether a spelling is public is decided by what is
# installed, which the package test checks for cli/ and python/.
configure_file(include/psoplan/version.h.in ${PROJECT_BINARY_DIR}/include/psoplan/version.h @ONLY)
add_library(psoplan_internal INTERFACE)
target_link_libraries(psoplan_internal INTERFACE psoplan_geometry_internal psoplan_planner_internal
                      psoplan_io_internal psoplan_figures_internal)

# psoplan::psoplan: the five libraries and the umbrella header (the executable is the target "psoplan").
add_library(psoplan_all INTERFACE)
set_target_properties(psoplan_all PROPERTIES EXPORT_NAME psoplan)
target_include_directories(psoplan_all INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(psoplan_all INTERFACE psoplan_batch psoplan_figures psoplan_io psoplan_planner psoplan_geometry)
add_library(psoplan::psoplan ALIAS psoplan_all)
add_subdirectory(cli)
include(tools/cmake/install.cmake)

if(PSOPLAN_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PSOPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PSOPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
