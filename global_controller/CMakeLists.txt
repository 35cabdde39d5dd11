add_library(rp_controller_core STATIC
  src/task_list.cpp
  src/stabilizer.cpp
  src/couple_axis.cpp
  src/formation.cpp
  src/speed_policy.cpp
  src/path_monitor.cpp
  src/fleet.cpp
  src/navigation.cpp
  src/target_provider.cpp
  src/traffic_model.cpp
  src/metrics.cpp
  src/report.cpp
  src/results.cpp
  src/stall.cpp
  src/team_sizing.cpp
  src/role_switch.cpp
  src/run.cpp
  src/run_recovery.cpp
  src/progress.cpp)
target_include_directories(rp_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_controller_core PUBLIC rp_common nlohmann_json::nlohmann_json PRIVATE rp_options)

# Samples <-> core types (generated types only, no middleware): fuzzed.
add_library(rp_controller_boundary STATIC src/boundary.cpp)
target_link_libraries(rp_controller_boundary PUBLIC rp_controller_core rp_idl PRIVATE rp_options)

add_library(rp_controller_node STATIC
  src/controller_node.cpp)
target_link_libraries(rp_controller_node PUBLIC rp_controller_boundary rp_dds PRIVATE rp_options)

add_executable(rp_controller src/main.cpp)
target_link_libraries(rp_controller PRIVATE rp_controller_node rp_options)
