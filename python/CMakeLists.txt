# The Python module: psoplan/_psoplan (pybind11) next to psoplan/__init__.py. Built into
# BUILD/python/psoplan/, which is importable as it is (PYTHONPATH=BUILD/python); pip installs it
# through python/psoplan_build.py, which calls this CMake.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(_psoplan MODULE src/module.cpp)
target_link_libraries(_psoplan PRIVATE psoplan::psoplan)
# The libraries' symbols stay inside the module: calls between them are then direct, not through
# the PLT as interposable exports of a shared object (that cost ~20 % of planning speed), and
# they cannot clash with another extension's copy of CGAL or Boost.
target_link_options(_psoplan PRIVATE -Wl,--exclude-libs,ALL)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/psoplan)
set_target_properties(_psoplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# the interpreter it is built for: `import psoplan` in another one names it (a NumPy it lacks)
configure_file(psoplan/_build_info.py.in ${package_dir}/_build_info.py @ONLY)
# the pure-Python part and the type stubs, copied beside the module whenever they change (also
# when the module itself is up to date: a POST_BUILD step would run only when it relinks)
set(python_files)
foreach(file __init__.py __init__.pyi py.typed)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/psoplan/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/psoplan/${file})
  list(APPEND python_files ${package_dir}/${file})
endforeach()
add_custom_target(psoplan_python_files ALL DEPENDS ${python_files})
add_dependencies(_psoplan psoplan_python_files)

if(PSOPLAN_BUILD_TESTS)
  # pytest exits 5 when it collects nothing: that is a failure here too
  add_test(NAME python.pytest
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PSOPLAN_CLI=$<TARGET_FILE:psoplan>
                   PSOPLAN_DATA=${PROJECT_SOURCE_DIR}/data
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # beside the other tests: pip reuses this build as it is (configured for this Python, nothing to
  # rebuild after the build ctest runs after) and builds nowhere else
  add_test(NAME python.pip_install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/check_pip.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip)
endif()
