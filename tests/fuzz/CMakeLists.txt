# libFuzzer targets (PBA_FUZZ, the `fuzz` preset; scripts/fuzz builds and runs them).
# The `fuzz` preset compiles the whole project with clang++ and -fsanitize=fuzzer-no-link,address,undefined, so the
# loader's code is instrumented; only these two executables link libFuzzer (-fsanitize=fuzzer: its main()). It
# leaves BUILD_TESTING off: tests/ (gtest, the suite cases, the browser test) is built and run under ASan + UBSan by
# the `asan` preset already, and would double this build's time; the `fuzz` ctest cases are only those below.
#
# A bad input must give an InputError: a crash, a sanitizer report, a hang (-timeout) or another exception is a
# bug. Found one (build/fuzz/artifacts/<fuzzer>/crash-*)? Reproduce, minimize, keep it as a regression:
#   build/fuzz/tests/fuzz/fuzz_<fuzzer> build/fuzz/artifacts/<fuzzer>/crash-...
#   build/fuzz/tests/fuzz/fuzz_<fuzzer> -minimize_crash=1 -runs=10000 -exact_artifact_path=tests/fuzz/regressions/<fuzzer>/<short-name> build/fuzz/artifacts/<fuzzer>/crash-...
# Every file of tests/fuzz/regressions/<fuzzer>/ is then replayed by `ctest --preset fuzz` (and by scripts/fuzz).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PBA_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: use `cmake --preset fuzz`")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*fuzzer-no-link")
  message(FATAL_ERROR "PBA_FUZZ needs the project compiled with -fsanitize=fuzzer-no-link,address,undefined "
                      "(CMAKE_CXX_FLAGS of the `fuzz` preset): use `cmake --preset fuzz`")
endif()

set(PBA_FUZZERS scene_loader trajectory_csv)
# Seeds (the same as scripts/fuzz's): the suite's own scene files and csv_seeds/ (valid and malformed CSVs of the
# fuzzer's embedded scenes), plus the bad inputs of tests/bad_inputs/ (docs/bad-inputs.md; each must give an
# InputError).
set(PBA_FUZZ_SEEDS_scene_loader ${PBA_SCENES_DIR}/*.toml ${PROJECT_SOURCE_DIR}/tests/bad_inputs/*.toml)
set(PBA_FUZZ_SEEDS_trajectory_csv ${CMAKE_CURRENT_SOURCE_DIR}/csv_seeds/* ${PROJECT_SOURCE_DIR}/tests/bad_inputs/*.csv)

foreach(name ${PBA_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE pba_cc_scene)  # the loader and the trajectory CSV reader
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)

  # Replay, each input run once: every crash once found (regressions/<fuzzer>/<short-name>: a ctest case of its
  # own, so that each one is reported) and all the seeds. Files, not folders: given folders, libFuzzer would take
  # the first one as its output corpus and write to it.
  file(GLOB regressions LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  foreach(input ${regressions})
    get_filename_component(short ${input} NAME)
    add_test(NAME fuzz.regression.${name}.${short} COMMAND fuzz_${name} -timeout=10 -rss_limit_mb=2048 ${input})
    set_tests_properties(fuzz.regression.${name}.${short} PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
  file(GLOB seeds LIST_DIRECTORIES false CONFIGURE_DEPENDS ${PBA_FUZZ_SEEDS_${name}})
  list(SORT seeds)
  add_test(NAME fuzz.seeds.${name} COMMAND fuzz_${name} -timeout=10 -rss_limit_mb=2048 ${seeds})
  set_tests_properties(fuzz.seeds.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
