include(GoogleTest)

# One test executable per layer; files are picked up by glob so adding a test file needs no edit here.
file(GLOB PBA_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${PBA_CORE_TESTS})
target_link_libraries(core_tests PRIVATE pba_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

file(GLOB PBA_ADAPTER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/adapters/*.cpp)
if(PBA_ADAPTER_TESTS)
  add_executable(adapter_tests ${PBA_ADAPTER_TESTS})
  target_link_libraries(adapter_tests PRIVATE pba_api GTest::gtest_main)
  foreach(a bullet ode box2d chipmunk dart jolt)
    if(TARGET pba_${a})
      target_link_libraries(adapter_tests PRIVATE pba_${a})
    endif()
  endforeach()
  target_compile_definitions(adapter_tests PRIVATE PBA_ADAPTER_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/adapters")
  gtest_discover_tests(adapter_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB PBA_CROSSCHECK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/*.cpp)
add_executable(crosscheck_tests ${PBA_CROSSCHECK_TESTS})
# Every stage of crosscheck (crosscheck/CMakeLists.txt): cli uses all the others.
target_link_libraries(crosscheck_tests PRIVATE pba_cc_cli nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(crosscheck_tests PRIVATE PBA_SCENES_DIR="${PBA_SCENES_DIR}"
                                                     PBA_CROSSCHECK_EXE="$<TARGET_FILE:crosscheck>"
                                                     PBA_BOUNCE_SOLVER_EXE="$<TARGET_FILE:bounce_solver>"
                                                     PBA_BAD_INPUTS_DOC="${PROJECT_SOURCE_DIR}/docs/bad-inputs.md"
                                                     PBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     PBA_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs"
                                                     PBA_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
# GradeExamples.*, BenchGrading.*: the example solvers a student starts from, graded on the whole suite, and timed.
set_property(SOURCE crosscheck/grade_examples_test.cpp crosscheck/bench_grading_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PBA_CPP_SOLVER_EXE="$<TARGET_FILE:cpp_solver>"
             PBA_PYTHON_SOLVER_DIR="${PROJECT_SOURCE_DIR}/crosscheck/cli/examples/python_solver")
add_dependencies(crosscheck_tests cpp_solver)
# Layout.*: the stages of crosscheck/ in their order (crosscheck/CMakeLists.txt) as "oracle,metrics,...", and the
# sources whose includes it checks.
get_property(PBA_STAGE_LIST GLOBAL PROPERTY PBA_CROSSCHECK_STAGES)
string(REPLACE ";" "," PBA_STAGE_LIST "${PBA_STAGE_LIST}")
set_property(SOURCE crosscheck/layout_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PBA_CROSSCHECK_STAGES="${PBA_STAGE_LIST}")
# IndependentOracle.* (oracle_independence_test.cpp): lists with nm the symbols that the oracle and metrics archives
# use and that core's solver archive defines.
set_property(SOURCE crosscheck/oracle_independence_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PBA_NM="${CMAKE_NM}" PBA_CORE_ARCHIVE="$<TARGET_FILE:pba_core>"
             PBA_ORACLE_ARCHIVE="$<TARGET_FILE:pba_cc_oracle>" PBA_METRICS_ARCHIVE="$<TARGET_FILE:pba_cc_metrics>")
# SuiteCases.*: asks ctest (-N) which suite cases this folder registers.
set_property(SOURCE crosscheck/suite_cases_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PBA_CTEST_EXE="${CMAKE_CTEST_COMMAND}" PBA_TESTS_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(crosscheck_tests DISCOVERY_TIMEOUT 60)

# The suite: every scene x profile that a check judges is a ctest case suite.<scene>.<profile> (label `suite`), added
# when ctest reads the tests (tests/suite_tests.cmake asks `crosscheck list --cases` for the pairs: no list here).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/suite_tests_include.cmake CONTENT
"set(PBA_CROSSCHECK \"$<TARGET_FILE:crosscheck>\")
set(PBA_SUITE_OUT \"${CMAKE_CURRENT_BINARY_DIR}/suite\")
include(\"${CMAKE_CURRENT_SOURCE_DIR}/suite_tests.cmake\")
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/suite_tests_include.cmake)

# Determinism: two runs of the whole suite write byte-identical reports, one with a worker at a time (-j 1), one
# with two (-j 2). In every preset (under the sanitizers too: the two runs then also prove the workers' report
# does not depend on their memory layout).
add_test(NAME suite.deterministic
         COMMAND sh -c "rm -rf a b && $<TARGET_FILE:crosscheck> run -j 1 --out a >/dev/null 2>&1; $<TARGET_FILE:crosscheck> run -j 2 --out b >/dev/null 2>&1; diff -r a b"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(suite.deterministic PROPERTIES LABELS suite TIMEOUT 1200)

# The offline HTML report in a real browser (label browser; tests/browser).
add_subdirectory(browser)

# format: every C++ file is as .clang-format says (scripts/format --check runs clang-format --dry-run --Werror);
# skipped, with the reason, where clang-format is not installed.
find_program(PBA_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(NOT PBA_CLANG_FORMAT)
  set(PBA_CLANG_FORMAT clang-format)
endif()
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check ${PBA_CLANG_FORMAT})
set_tests_properties(format PROPERTIES SKIP_RETURN_CODE 77)

# mutants.apply: every seeded defect of tests/mutants/ still applies to core/ as it is now and changes core/ only, and
# reports/mutants.md lists exactly those patches (scripts/mutants --check builds nothing; docs/tests.md, "Mutants").
add_test(NAME mutants.apply COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutants --check)
