# pba_crosscheck: loader, analytic oracle, runner, metrics, checks, report writer. `crosscheck`: the CLI.
add_library(pba_crosscheck STATIC
  analytic.cpp analytic_events.cpp analytic_oscillator.cpp analytic_rigid.cpp bench.cpp errata.cpp catalog.cpp checks.cpp expr.cpp loader.cpp loader_checks.cpp loader_fields.cpp loader_forces.cpp metrics.cpp metrics_oscillator.cpp metrics_scene.cpp plots.cpp profiles.cpp report.cpp
  runner.cpp suite.cpp summary.cpp trajectory_csv.cpp verify.cpp)
target_link_libraries(pba_crosscheck PUBLIC pba_core nlohmann_json::nlohmann_json)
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
