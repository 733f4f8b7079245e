set(PSOPLAN_TEST_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${PSOPLAN_TEST_TMP})

add_executable(psoplan_tests
  tests_main.cpp
  test_cspace.cpp
  test_large_pieces.cpp
  test_predicates.cpp
  test_validator.cpp
  test_judge_index.cpp
  test_curves.cpp
  test_io.cpp
  test_problem.cpp
  test_figures.cpp
  test_gis_input.cpp
  test_planner.cpp
  test_optimal.cpp
  test_corner_graph.cpp
  test_properties.cpp
  test_degenerate.cpp
  test_solve.cpp
  test_true_disk.cpp
  test_convex_ring.cpp
  test_line_feasibility.cpp
  test_prepared_world.cpp
  test_api_numbers.cpp
  test_batch.cpp
  test_moving_planners.cpp
  test_moving_limits.cpp
  test_timed_validation.cpp
  test_timed_properties.cpp
  test_motion_io.cpp
  test_moving_maps.cpp
  test_moving_figures.cpp
  test_departures.cpp
  test_moving_targets.cpp
  test_waiting_places.cpp)
# Tests may reach every library's internal headers (psoplan_internal: the planners, predicates,
# the disk polygon, the Minkowski-sum check, the figures' text measure in figures/src/svg_drawing.h).
target_compile_definitions(psoplan_tests PRIVATE PSOPLAN_TEST_TMP="${PSOPLAN_TEST_TMP}" PSOPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           PSOPLAN_MOVING34_DIR="${CMAKE_CURRENT_SOURCE_DIR}/moving34")
# gmpxx: the independent rational judge of tests/reference_check.h
target_link_libraries(psoplan_tests PRIVATE psoplan::psoplan psoplan_internal CGAL::CGAL Catch2::Catch2
                                            nlohmann_json::nlohmann_json gmpxx gmp)

include(${Catch2_DIR}/Catch.cmake)
# --warn NoTests: a test name that matches nothing (a ";" splits names in CTest) fails
catch_discover_tests(psoplan_tests EXTRA_ARGS --warn NoTests)

foreach(case plan_outputs json_stdout same_seed_same_path polygon_file_direct overrides
        validate_verdicts validate_bad_paths validate_curves bad_scenarios no_path unwritable_output render planners hardening batch help
        scenario_kinds output_collisions usage_errors report_fields validate_detail batch_inputs batch_output
        batch_settings gis_input readme_examples cspace_curves paper_reference prepared_world figure_flags
        batch_obstacles_flag validate_endpoints_from_path validate_crossing cli_messages moving_validate after_arrival moving_plan moving_plan_refused
        moving_figures moving_maps moving_plan_figure numbers_printed
        batch_write_faults batch_resume_checks merge_incomplete moving_time_limit
        cspace_long_edges huge_convex_polygon)
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases.sh $<TARGET_FILE:psoplan>
                   ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli ${case})
endforeach()
# Doors a hair either side of 2r (issue 33): every width and feature pair, planned by visibility and
# checked against tests/doors/door_family.py's own reference optimum (bench/doors.py: the full family).
# tests/doors/open_quick.txt lists the scenes issue 33 has still to fix: a new failure fails, and so
# does a listed scene that passes (the list only shrinks).
add_test(NAME doors.family
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doors/door_family.py --psoplan $<TARGET_FILE:psoplan>
                 --check --quick --open ${CMAKE_CURRENT_SOURCE_DIR}/doors/open_quick.txt)
# Every figure kind: valid SVG 1.1, drawn without warnings, and as its reviewed reference PNG
# (tests/figures/check_figures.sh ... --update writes new references to review).
add_test(NAME figures.reference_images
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures/check_figures.sh $<TARGET_FILE:psoplan>
                 ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/figures)
# The installed package and the examples built against it (not in sanitizer or fuzz builds,
# whose instrumented libraries a plain consumer cannot link).
if(NOT PSOPLAN_SANITIZE AND NOT PSOPLAN_FUZZ)
  add_test(NAME package.install_and_examples
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package)
endif()
add_subdirectory(fuzz)
