add_library(rp_planner_core STATIC
  src/layered_grid.cpp
  src/ompl_planner.cpp
  src/plan_output.cpp
  src/planner.cpp
  src/termination.cpp
  src/validity.cpp)
target_include_directories(rp_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OMPL's headers stay private to this library, and SYSTEM so our warnings do
# not fire on Boost.
target_include_directories(rp_planner_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(rp_planner_core PUBLIC rp_common PRIVATE ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json rp_options)

# Samples <-> core types (generated types only, no middleware): fuzzed.
add_library(rp_planner_boundary STATIC src/boundary.cpp)
target_link_libraries(rp_planner_boundary PUBLIC rp_planner_core rp_idl PRIVATE rp_options)

add_library(rp_planner_node STATIC
  src/planner_node.cpp)
target_link_libraries(rp_planner_node PUBLIC rp_planner_boundary rp_dds PRIVATE rp_options)

add_executable(rp_planner src/main.cpp)
target_link_libraries(rp_planner PRIVATE rp_planner_node rp_options)

add_executable(rp_plan src/plan_main.cpp)
target_link_libraries(rp_plan PRIVATE rp_planner_core CLI11::CLI11 rp_options)

add_executable(rp_plan_bench bench/plan_bench.cpp)
target_link_libraries(rp_plan_bench PRIVATE rp_planner_core CLI11::CLI11 rp_options)
target_compile_definitions(rp_plan_bench PRIVATE RP_BENCH_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_1000x800.yaml")
