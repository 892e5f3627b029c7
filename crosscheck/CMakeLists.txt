# crosscheck: the harness, in folders by pipeline stage. Each stage is a static library pba_cc_<stage> that may use
# (include and link) only the stages defined above it; pba_crosscheck_stage() refuses a later one at configure
# time, and the test Layout.* (tests/crosscheck/layout_test.cpp) fails on an #include from a stage to a later one.
# scenes/ is the suite's data, not a stage.
set_property(GLOBAL PROPERTY PBA_CROSSCHECK_STAGES "")

# pba_crosscheck_stage(<stage> SOURCES <files of the folder <stage>/> [STAGES_PUBLIC <earlier stages>]
#                      [STAGES_PRIVATE <earlier stages>] [LIBS_PUBLIC <targets>] [LIBS_PRIVATE <targets>])
function(pba_crosscheck_stage stage)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;STAGES_PUBLIC;STAGES_PRIVATE;LIBS_PUBLIC;LIBS_PRIVATE")
  get_property(earlier GLOBAL PROPERTY PBA_CROSSCHECK_STAGES)
  add_library(pba_cc_${stage} STATIC)
  foreach(source ${arg_SOURCES})
    target_sources(pba_cc_${stage} PRIVATE ${stage}/${source})
  endforeach()
  foreach(scope PUBLIC PRIVATE)
    foreach(used ${arg_STAGES_${scope}})
      if(NOT used IN_LIST earlier)
        list(JOIN earlier ", " allowed)
        message(FATAL_ERROR "crosscheck/${stage} uses crosscheck/${used}: a stage may use only the stages before it "
                            "(${allowed})")
      endif()
      target_link_libraries(pba_cc_${stage} ${scope} pba_cc_${used})
    endforeach()
    target_link_libraries(pba_cc_${stage} ${scope} ${arg_LIBS_${scope}})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY PBA_CROSSCHECK_STAGES ${stage})
endfunction()

set(PBA_ENGINES "")
foreach(a bullet ode box2d chipmunk dart jolt)
  if(TARGET pba_${a})
    list(APPEND PBA_ENGINES pba_${a})
  endif()
endforeach()
if(TARGET tomlplusplus::tomlplusplus)
  set(PBA_TOML tomlplusplus::tomlplusplus)
else()
  set(PBA_TOML PkgConfig::TOMLPP)
endif()

# The analytic oracle: closed forms and event-exact motion of the course's scenes (the `analytic` profile), with its
# own contact mechanics (rigid_contact_oracle). It and the metrics link core's API only (pba_api), not the solver
# (pba_core) they judge: test IndependentOracle.* checks it.
pba_crosscheck_stage(oracle
  SOURCES analytic_engine.cpp analytic_events.cpp analytic_oscillator.cpp analytic_rigid.cpp rigid_contact_oracle.cpp
  LIBS_PUBLIC pba_api)
# The profile registry: every profile's name, kind, uses, description and engine (core's variants, the oracle, the
# adapters that were built). Right after the oracle, because scene files name profiles.
pba_crosscheck_stage(profiles
  SOURCES profile_registry.cpp engine_servers.cpp
  STAGES_PRIVATE oracle
  LIBS_PUBLIC pba_core
  LIBS_PRIVATE ${PBA_ENGINES})
# What a check measures on a run (trajectory.h): apexes, impacts, rest, deviations, energy, oscillations; the
# metric registry (each metric's name, scope, quantities and measure function).
pba_crosscheck_stage(metrics
  SOURCES metric_registry.cpp metrics.cpp metrics_oscillator.cpp metrics_scene.cpp
  STAGES_PRIVATE oracle
  LIBS_PUBLIC pba_api)
# Scene files: the format, the loader and its limits, check expressions and their quantities, the suite's files,
# a solver's trajectory CSV (verify), and the resolved scene as JSON for a solver (`crosscheck scene --json`, with
# its small JSON writer). The loader evaluates expressions with the scene's physical quantities, which the oracle
# and the metrics compute: hence those two stages come first.
pba_crosscheck_stage(scene
  SOURCES expr.cpp expression_fields.cpp input_file.cpp json_writer.cpp loader.cpp loader_checks.cpp loader_forces.cpp
          loader_problems.cpp loader_values.cpp object_names.cpp one_sided_triangles.cpp overlap_and_run_size.cpp quantities.cpp
          scene_json.cpp suite.cpp table_reader.cpp trajectory_csv.cpp
  STAGES_PUBLIC metrics profiles
  STAGES_PRIVATE oracle
  LIBS_PUBLIC pba_core ${PBA_TOML})
# Engine runs: the runner (one run, the runs a scene's checks need, engines from the profile registry) and the
# formatting of numbers that messages and the report share.
pba_crosscheck_stage(run
  SOURCES number_format.cpp reference_invariants.cpp runner.cpp
  STAGES_PUBLIC profiles scene metrics
  STAGES_PRIVATE oracle
  LIBS_PUBLIC pba_core)
# Checks: each check of a scene judged on each profile (measured vs reference vs tolerance), as rows; a scene's
# result (its runs, then its checks, then the runs reduced to what the report uses).
pba_crosscheck_stage(checks
  SOURCES checks.cpp scene_result.cpp verdict.cpp
  STAGES_PUBLIC run scene metrics
  STAGES_PRIVATE oracle metrics scene)
# Workers: a suite's scenes in worker processes, their results sent back to the parent as CBOR.
pba_crosscheck_stage(workers
  SOURCES case_schedule.cpp parallel.cpp result_message.cpp shard.cpp solver_process.cpp
  STAGES_PUBLIC checks
  STAGES_PRIVATE scene
  LIBS_PRIVATE nlohmann_json::nlohmann_json)
# The report: checks.csv, results.json, summary.md, plots, index.html, errata, the report folder.
pba_crosscheck_stage(report
  SOURCES errata.cpp html.cpp html_matrix.cpp html_text.cpp plots.cpp report.cpp report_folder.cpp summary.cpp
  STAGES_PUBLIC checks
  STAGES_PRIVATE run metrics scene
  LIBS_PRIVATE nlohmann_json::nlohmann_json)
# index.html's style sheet and script live in report/report_assets/ as files of their own and are compiled in as
# strings (crosscheck/report/report_assets.h, generated).
set(PBA_ASSETS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/crosscheck/report/report_assets.h)
set(PBA_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report/report_assets)
add_custom_command(OUTPUT ${PBA_ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DCSS=${PBA_ASSETS_DIR}/report.css -DJS=${PBA_ASSETS_DIR}/replay.js -DOUT=${PBA_ASSETS_HEADER}
          -P ${PBA_ASSETS_DIR}/embed.cmake
  DEPENDS ${PBA_ASSETS_DIR}/report.css ${PBA_ASSETS_DIR}/replay.js ${PBA_ASSETS_DIR}/embed.cmake
  COMMENT "Embedding index.html's style and script")
target_sources(pba_cc_report PRIVATE ${PBA_ASSETS_HEADER})
target_include_directories(pba_cc_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The commands: run (main.cpp), bench, verify, grade, merge, scene; the executable is `crosscheck`.
pba_crosscheck_stage(cli
  SOURCES bench.cpp bench_grading.cpp bench_measure.cpp bench_quality.cpp grade.cpp grade_merge.cpp merge.cpp run_end.cpp
          solver_columns.cpp verify.cpp verify_checks.cpp verify_json.cpp verify_models.cpp verify_readings.cpp
  STAGES_PUBLIC report workers checks run scene
  STAGES_PRIVATE metrics
  LIBS_PUBLIC pba_core
  # bench builds Bullet, ODE and Box2D with their walls as boxes (the adapters' WallShape), beside the registry
  LIBS_PRIVATE nlohmann_json::nlohmann_json ${PBA_ENGINES})

add_executable(crosscheck cli/main.cpp)
target_link_libraries(crosscheck PRIVATE pba_cc_cli CLI11::CLI11)
target_compile_definitions(crosscheck PRIVATE PBA_SCENES_DIR="${PBA_SCENES_DIR}")

# The example solvers of docs/verify.md (a student's particle code, with classic bugs).
add_executable(bounce_solver cli/examples/bounce_solver.cpp)
# The C++ solver a student can start from (cli/examples/cpp_solver/README.md): the standard library only.
add_executable(cpp_solver cli/examples/cpp_solver/solve.cpp cli/examples/cpp_solver/json_reader.cpp)
# The judge runs a solver under a 4 GiB RLIMIT_AS (workers/solver_process.h), and AddressSanitizer reserves terabytes
# of shadow address space at start: under the sanitizers the example gets the undefined-behaviour one only.
if(PBA_SANITIZE)
  set_target_properties(cpp_solver PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
  target_compile_options(cpp_solver PRIVATE -Wall -Wextra $<$<BOOL:${PBA_WERROR}>:-Werror> -fsanitize=undefined
                                            -fno-sanitize-recover=undefined)
  target_link_options(cpp_solver PRIVATE -fsanitize=undefined)
endif()
# bench --scenario grading times the example solvers by default (cli/bench_grading.h).
set_property(SOURCE cli/bench_grading.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PBA_CPP_SOLVER_EXE="$<TARGET_FILE:cpp_solver>" PBA_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cli/examples")
add_dependencies(crosscheck cpp_solver)
