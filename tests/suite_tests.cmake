# SPDX-License-Identifier: MIT
# Run by ctest (a TEST_INCLUDE_FILES script, the way gtest_discover_tests adds its cases): one case
# suite.<scene>.<profile> per scene file and per profile of `crosscheck list --profiles`, so the profile names live in
# the registry only (crosscheck/profiles/profile_registry.cpp). Set by tests/CMakeLists.txt: PBA_CROSSCHECK (the
# executable), PBA_SUITE_SCENES (the scene names), PBA_SUITE_OUT (the folder of the cases' reports).
if(NOT EXISTS "${PBA_CROSSCHECK}")
  add_test(suite_NOT_BUILT "${PBA_CROSSCHECK}")  # fails, as gtest_discover_tests' *_NOT_BUILT does: build first
  return()
endif()
execute_process(COMMAND "${PBA_CROSSCHECK}" list --profiles OUTPUT_VARIABLE pba_profiles RESULT_VARIABLE pba_rc)
if(NOT pba_rc EQUAL 0)  # a case that fails and says why, instead of stopping every other test
  add_test(suite_NOT_DISCOVERED "${PBA_CROSSCHECK}" list --profiles)
  return()
endif()
string(STRIP "${pba_profiles}" pba_profiles)
string(REPLACE "\n" ";" pba_profiles "${pba_profiles}")
# A profile the scene cannot express exits 0 with "skipped"; a failed check exits 1.
foreach(pba_scene ${PBA_SUITE_SCENES})
  foreach(pba_profile ${pba_profiles})
    set(pba_case suite.${pba_scene}.${pba_profile})
    add_test(${pba_case} "${PBA_CROSSCHECK}" run ${pba_scene} --engine ${pba_profile}
             --out "${PBA_SUITE_OUT}/${pba_scene}.${pba_profile}")
    set_tests_properties(${pba_case} PROPERTIES LABELS suite)
  endforeach()
endforeach()
