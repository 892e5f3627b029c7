# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(pba_crosscheck LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PBA_WERROR "Treat warnings as errors (on in CI presets)" OFF)
option(PBA_SANITIZE "Build with address + undefined-behaviour sanitizers" OFF)
option(PBA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++ only: the `fuzz` preset)" OFF)

add_compile_options(-Wall -Wextra)
if(PBA_WERROR)
  add_compile_options(-Werror)
endif()
if(PBA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Bullet: the double-precision build only (notes/engines.md §6: FindBullet returns the float libraries).
pkg_check_modules(BULLET64 IMPORTED_TARGET bullet-float64)
pkg_check_modules(ODE IMPORTED_TARGET ode>=0.16)
find_package(box2d 2.4 CONFIG QUIET)
# Chipmunk2D 7 (libchipmunk-dev): neither a pkg-config file nor a CMake config ships with it.
find_path(CHIPMUNK_INCLUDE_DIR chipmunk/chipmunk.h)
find_library(CHIPMUNK_LIBRARY chipmunk)
# DART: its core library only (FCL collision is part of it); DARTConfig pulls in FCL, assimp, Boost and octomap.
find_package(DART 6.12 CONFIG QUIET COMPONENTS dart)
# Jolt: node and the npm package jolt-physics in adapters/jolt/node_modules (scripts/setup installs it). Its runs go
# to node servers kept between runs (adapters/jolt/jolt_engine.h); -DPBA_WITH_JOLT=OFF leaves its profiles "not
# built", for a quicker suite (docs/profiles.md, "jolt").
option(PBA_WITH_JOLT "Build the jolt profiles (node + WebAssembly, when node and adapters/jolt/node_modules are there)" ON)
find_program(PBA_NODE_EXECUTABLE node)
set(PBA_JOLT_FOUND OFF)
if(PBA_WITH_JOLT AND PBA_NODE_EXECUTABLE
   AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/adapters/jolt/node_modules/jolt-physics/package.json")
  set(PBA_JOLT_FOUND ON)
endif()
message(STATUS "Jolt (PBA_WITH_JOLT ${PBA_WITH_JOLT}, node ${PBA_NODE_EXECUTABLE}, adapters/jolt/node_modules): ${PBA_JOLT_FOUND}")
find_package(tomlplusplus QUIET)
if(NOT tomlplusplus_FOUND)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

set(PBA_SCENES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/scenes")

add_subdirectory(core)
add_subdirectory(adapters)
add_subdirectory(crosscheck)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PBA_FUZZ)
  enable_testing()  # their replay tests (tests/fuzz), also when the fuzz preset leaves BUILD_TESTING off
  add_subdirectory(tests/fuzz)
endif()
