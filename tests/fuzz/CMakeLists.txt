# Fuzz targets for the scenario reader, the WKT readers, validate and the in-memory API (tools/fuzz.sh runs them
# with libFuzzer under clang). In every build each is also linked with a replay driver that runs
# it on its kept corpus (corpus/<target>/), as an ordinary test.
foreach(target fuzz_scenario fuzz_wkt fuzz_validate fuzz_api)
  set(libs psoplan::psoplan psoplan_internal)
  if(target STREQUAL fuzz_validate)
    list(APPEND libs gmpxx gmp)
  endif()
  if(PSOPLAN_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp replay_main.cpp)
    add_test(NAME fuzz_corpus.${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_corpus.${target} PROPERTIES WORKING_DIRECTORY ${PSOPLAN_TEST_TMP})
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE ${libs})
endforeach()
