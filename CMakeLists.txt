# swarmsar: decentralised quadrotor swarm for search and rescue.
cmake_minimum_required(VERSION 3.22)
project(swarmsar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARM_BUILD_TESTS "Build the test suite" ON)
option(SWARM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SWARM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(SWARM_FUZZ "Build the libFuzzer harnesses (clang; every target instrumented)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings are errors in our own code; generated IDL code gets the compiler defaults.
set(SWARM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Werror)
if(SWARM_SANITIZE)
  # GCC 12 reports false "maybe uninitialized" warnings inside libstdc++ under ASan.
  list(APPEND SWARM_WARNINGS -Wno-maybe-uninitialized)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and frees through its own
  # aligned allocator, which breaks on Eigen objects made inside the (unsanitised) Ceres
  # library. glibc's malloc is 16-byte aligned on x86-64, as Eigen assumes without ASan.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SWARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWARM_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Applies the project's warning flags to one of our own targets.
function(swarm_warnings target)
  target_compile_options(${target} PRIVATE ${SWARM_WARNINGS})
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2 REQUIRED)
find_package(Pagmo 2.18 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(agent)
add_subdirectory(groundstation)
add_subdirectory(tools)

# --- Dependency rule: the core never links the process edge (swarm::app) or a tool; the
# product (agent/, groundstation/) and swarm::app never link a tools/ target.
get_directory_property(SWARM_TOOL_TARGETS DIRECTORY tools BUILDSYSTEM_TARGETS)
get_directory_property(agent_targets DIRECTORY agent BUILDSYSTEM_TARGETS)
get_directory_property(gs_targets DIRECTORY groundstation BUILDSYSTEM_TARGETS)
function(swarm_forbid_links targets forbidden why)
  foreach(target IN LISTS targets)
    set(closure)
    swarm_collect_links(${target} closure)
    foreach(bad IN LISTS forbidden)
      if(bad IN_LIST closure)
        message(FATAL_ERROR "Dependency rule broken: ${target} links ${bad}. ${why}")
      endif()
    endforeach()
  endforeach()
endfunction()
swarm_forbid_links("${SWARM_PURE_TARGETS};swarm_comms" "swarm_app;swarm::app;${SWARM_TOOL_TARGETS}"
                   "The core never links the process edge or a tool.")
swarm_forbid_links("${agent_targets};${gs_targets};swarm_app" "${SWARM_TOOL_TARGETS}"
                   "The product never links a tools/ target.")

if(SWARM_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SWARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
