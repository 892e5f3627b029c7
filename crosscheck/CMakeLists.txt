# pba_crosscheck: loader, analytic oracle, runner, metrics, checks, report writer. `crosscheck`: the CLI.
add_library(pba_crosscheck STATIC
  analytic.cpp analytic_events.cpp analytic_oscillator.cpp analytic_rigid.cpp bench.cpp errata.cpp catalog.cpp input_file.cpp checks.cpp expr.cpp loader.cpp loader_checks.cpp loader_fields.cpp loader_forces.cpp loader_start.cpp loader_values.cpp metrics.cpp metrics_oscillator.cpp metrics_scene.cpp plots.cpp profiles.cpp quantities.cpp report.cpp report_folder.cpp
  html.cpp parallel.cpp result_codec.cpp runner.cpp suite.cpp summary.cpp trajectory_csv.cpp verify.cpp)
target_link_libraries(pba_crosscheck PUBLIC pba_core nlohmann_json::nlohmann_json)
# index.html's style sheet and script live in report_assets/ as files of their own and are compiled in as strings.
set(PBA_ASSETS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/crosscheck/report_assets.h)
add_custom_command(OUTPUT ${PBA_ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/report_assets/report.css
          -DJS=${CMAKE_CURRENT_SOURCE_DIR}/report_assets/replay.js -DOUT=${PBA_ASSETS_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report_assets/embed.cmake
  DEPENDS report_assets/report.css report_assets/replay.js report_assets/embed.cmake
  COMMENT "Embedding index.html's style and script")
target_sources(pba_crosscheck PRIVATE ${PBA_ASSETS_HEADER})
target_include_directories(pba_crosscheck PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
if(TARGET tomlplusplus::tomlplusplus)
  target_link_libraries(pba_crosscheck PUBLIC tomlplusplus::tomlplusplus)
else()
  target_link_libraries(pba_crosscheck PUBLIC PkgConfig::TOMLPP)
endif()
foreach(a bullet ode box2d)
  if(TARGET pba_${a})
    target_link_libraries(pba_crosscheck PUBLIC pba_${a})
  endif()
endforeach()

add_executable(crosscheck main.cpp)
target_link_libraries(crosscheck PRIVATE pba_crosscheck CLI11::CLI11)
target_compile_definitions(crosscheck PRIVATE PBA_SCENES_DIR="${PBA_SCENES_DIR}")

# The example solvers of the README's "Grading your own solver" (a student's particle code, with classic bugs).
add_executable(bounce_solver examples/bounce_solver.cpp)
