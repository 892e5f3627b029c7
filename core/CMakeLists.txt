# pba_api: math + scene + engine interface (header data and scene helpers); pba_core: the in-house solver.
add_library(pba_api STATIC api/scene.cpp)
target_include_directories(pba_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pba_api PUBLIC Eigen3::Eigen)

add_library(pba_core STATIC
  engine/core_engine.cpp
  engine/rigid_world.cpp
  integrators/euler.cpp
  integrators/runge_kutta.cpp
  forces/forces.cpp
  forces/force_field.cpp
  collision/point_plane.cpp
  collision/sphere_sphere.cpp
  response/sphere_sphere.cpp
  response/point_plane.cpp
  rigid2d/polygon.cpp
  rigid2d/rigid_body.cpp
  collision/polygon_contact.cpp
  response/rigid_impulse.cpp
  broadphase/broadphase.cpp
  broadphase/brute_force.cpp
  broadphase/sweep_and_prune.cpp
  broadphase/uniform_grid.cpp)
target_link_libraries(pba_core PUBLIC pba_api)
