cmake_minimum_required(VERSION 3.25)
project(rigorpush VERSION 0.1.0 LANGUAGES CXX)

# Every executable lands in build/bin so the launch scripts find one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; launch_scripts/fuzz.sh)" OFF)
set(RP_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (launch_scripts/sanitize.sh)")

# Sanitizers on everything, generated code included, so that a report names
# the true culprit; a report is fatal (no recovery), so a test that trips
# one fails.
if(RP_SANITIZE)
  add_compile_options(-fsanitize=${RP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RP_SANITIZE})
endif()
if(RP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RP_BUILD_FUZZERS needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(box2d REQUIRED)
find_package(ompl REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)

# Settings shared by every target of ours: C++20, warnings on. Kept on an
# interface target so nothing leaks into the generated IDL code's flags.
add_library(rp_options INTERFACE)
target_compile_features(rp_options INTERFACE cxx_std_20)
target_compile_options(rp_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(physics_server)
add_subdirectory(global_controller)
add_subdirectory(robot_agent)
add_subdirectory(recorder)
add_subdirectory(viewer)
add_subdirectory(tools)

if(RP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(RP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
