# SPDX-License-Identifier: MIT
# Run by ctest (a TEST_INCLUDE_FILES script, the way gtest_discover_tests adds its cases): one case
# suite.<scene>.<profile> per line of `crosscheck list --cases`, i.e. per scene and profile that one of the scene's
# checks judges (a pair whose checks only inform, or that no check names, would be a case that judges nothing).
# The names live in the scene files and the registry only. Set by tests/CMakeLists.txt: PBA_CROSSCHECK (the
# executable), PBA_SUITE_OUT (the folder of the cases' reports).
if(NOT EXISTS "${PBA_CROSSCHECK}")
  add_test(suite_NOT_BUILT "${PBA_CROSSCHECK}")  # fails, as gtest_discover_tests' *_NOT_BUILT does: build first
  return()
endif()
execute_process(COMMAND "${PBA_CROSSCHECK}" list --cases OUTPUT_VARIABLE pba_cases RESULT_VARIABLE pba_rc)
if(NOT pba_rc EQUAL 0)  # a case that fails and says why, instead of stopping every other test
  add_test(suite_NOT_DISCOVERED "${PBA_CROSSCHECK}" list --cases)
  return()
endif()
string(STRIP "${pba_cases}" pba_cases)
string(REPLACE "\n" ";" pba_cases "${pba_cases}")
# A failed check exits 1. A run that judged no row (the engine cannot express the scene, or is not built: every row
# n/a) exits 77 (--skip-code), which ctest reports as skipped, not passed.
foreach(pba_case_line ${pba_cases})
  string(REPLACE " " ";" pba_pair "${pba_case_line}")
  list(GET pba_pair 0 pba_scene)
  list(GET pba_pair 1 pba_profile)
  set(pba_case suite.${pba_scene}.${pba_profile})
  add_test(${pba_case} "${PBA_CROSSCHECK}" run ${pba_scene} --engine ${pba_profile} --skip-code 77
           --out "${PBA_SUITE_OUT}/${pba_scene}.${pba_profile}")
  set_tests_properties(${pba_case} PROPERTIES LABELS suite SKIP_RETURN_CODE 77)
endforeach()
