# Each adapter depends on pba_api only. A missing package skips the adapter; the report says "not built".
if(BULLET64_FOUND)
  add_library(pba_bullet STATIC bullet/bullet_engine.cpp bullet/product_rule.cpp bullet/rigid2d.cpp)
  target_link_libraries(pba_bullet PUBLIC pba_api PRIVATE PkgConfig::BULLET64)
  target_compile_definitions(pba_bullet PUBLIC PBA_HAVE_BULLET=1)
endif()
if(ODE_FOUND)
  add_library(pba_ode STATIC ode/ode_engine.cpp ode/ode_collision.cpp)
  target_link_libraries(pba_ode PUBLIC pba_api PRIVATE PkgConfig::ODE)
  target_compile_definitions(pba_ode PUBLIC PBA_HAVE_ODE=1)
endif()
if(box2d_FOUND)
  add_library(pba_box2d STATIC box2d/box2d_engine.cpp box2d/box2d_scene.cpp)
  target_link_libraries(pba_box2d PUBLIC pba_api PRIVATE box2d::box2d)
  target_compile_definitions(pba_box2d PUBLIC PBA_HAVE_BOX2D=1)
endif()
# Jolt: the npm package's WebAssembly build, run by node (solve.mjs); found when node and
# adapters/jolt/node_modules/jolt-physics (scripts/setup: npm ci from the lock file) are there.
if(PBA_JOLT_FOUND)
  add_library(pba_jolt STATIC jolt/jolt_engine.cpp jolt/jolt_scene_json.cpp jolt/node_process.cpp)
  target_link_libraries(pba_jolt PUBLIC pba_api PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(pba_jolt PUBLIC PBA_HAVE_JOLT=1
                             PRIVATE PBA_NODE_EXECUTABLE="${PBA_NODE_EXECUTABLE}"
                                     PBA_JOLT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/jolt/solve.mjs")
endif()
