# Unit tests: one executable per pure library.
function(rp_unit_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main rp_options ${ARGN})
  target_compile_definitions(${name} PRIVATE RP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    RP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

rp_unit_test(geometry_test unit/geometry_test.cpp rp_common)
rp_unit_test(scenario_test unit/scenario_test.cpp rp_common)
rp_unit_test(traffic_test unit/traffic_test.cpp rp_common)
rp_unit_test(push_rule_test unit/push_rule_test.cpp rp_common)
rp_unit_test(peer_watch_test unit/peer_watch_test.cpp rp_common)
rp_unit_test(trust_test unit/trust_test.cpp rp_common)
rp_unit_test(hop_log_test unit/hop_log_test.cpp rp_common)
rp_unit_test(noise_test unit/noise_test.cpp rp_common)
rp_unit_test(pose_filter_test unit/pose_filter_test.cpp rp_common)
rp_unit_test(mcap_test unit/mcap_test.cpp rp_mcap)
rp_unit_test(scene_test unit/scene_test.cpp rp_scene_cdr rp_view_core)
rp_unit_test(dds_profiles_test unit/dds_profiles_test.cpp rp_dds)
rp_unit_test(planner_test unit/planner_test.cpp rp_planner_core)
rp_unit_test(planner_boundary_test unit/planner_boundary_test.cpp rp_planner_boundary)
rp_unit_test(experiments_test unit/experiments_test.cpp rp_planner_core)
rp_unit_test(physics_world_test unit/physics_world_test.cpp rp_physics_core)
rp_unit_test(lockstep_barrier_test unit/lockstep_barrier_test.cpp rp_physics_core)
rp_unit_test(task_list_test unit/task_list_test.cpp rp_controller_core)
rp_unit_test(stabilizer_test unit/stabilizer_test.cpp rp_controller_core)
rp_unit_test(couple_axis_test unit/couple_axis_test.cpp rp_controller_core)
rp_unit_test(formation_test unit/formation_test.cpp rp_controller_core)
rp_unit_test(path_monitor_test unit/path_monitor_test.cpp rp_controller_core)
rp_unit_test(speed_policy_test unit/speed_policy_test.cpp rp_controller_core)
rp_unit_test(fleet_test unit/fleet_test.cpp rp_controller_core)
rp_unit_test(navigation_test unit/navigation_test.cpp rp_controller_core)
rp_unit_test(target_provider_test unit/target_provider_test.cpp rp_controller_core)
rp_unit_test(metrics_test unit/metrics_test.cpp rp_controller_core)
rp_unit_test(report_test unit/report_test.cpp rp_controller_core)
rp_unit_test(traffic_model_test unit/traffic_model_test.cpp rp_controller_core)
rp_unit_test(run_test unit/run_test.cpp rp_controller_core)
rp_unit_test(progress_test unit/progress_test.cpp rp_controller_core)
rp_unit_test(stall_test unit/stall_test.cpp rp_controller_core)
rp_unit_test(team_sizing_test unit/team_sizing_test.cpp rp_controller_core)
rp_unit_test(role_switch_test unit/role_switch_test.cpp rp_controller_core)
rp_unit_test(scenario_gen_test unit/scenario_gen_test.cpp rp_scenario_gen_core)
rp_unit_test(results_test unit/results_test.cpp rp_controller_core)
rp_unit_test(robot_brain_test unit/robot_brain_test.cpp rp_robot_core)
rp_unit_test(behaviors_test unit/behaviors_test.cpp rp_robot_core)
rp_unit_test(arbiter_test unit/arbiter_test.cpp rp_robot_core)
rp_unit_test(seek_drive_test unit/seek_drive_test.cpp rp_robot_core)
rp_unit_test(lockstep_follower_test unit/lockstep_follower_test.cpp rp_robot_core)

# Integration tests: real processes on private DDS domains, one at a time so
# their lockstep runs do not compete for the two cores.
add_executable(inject_bad_samples integration/inject_bad_samples.cpp)
target_link_libraries(inject_bad_samples PRIVATE rp_dds rp_options)
add_executable(rogue_participant integration/rogue_participant.cpp)
target_link_libraries(rogue_participant PRIVATE rp_dds rp_options)

# One integration test executable: real processes, run one test at a time;
# every executable and tool of ours built first.
function(rp_integration_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json rp_options)
  target_compile_definitions(${name} PRIVATE
    RP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RP_RUNS_DIR="${CMAKE_BINARY_DIR}/test_runs"
    RP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    RP_JS_DIR="${CMAKE_BINARY_DIR}/js"
    RP_INJECT="$<TARGET_FILE:inject_bad_samples>"
    RP_ROGUE="$<TARGET_FILE:rogue_participant>")
  add_dependencies(${name} rp_planner rp_physics rp_controller rp_robot rp_scenario_check rp_traffic rp_record
    rp_replay rp_view rp_mcap_info rp_plan rp_plan_request rp_plan_bench rp_postmortem inject_bad_samples rogue_participant)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 30
    PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 LABELS integration)
endfunction()

rp_integration_test(system_test integration/system_test.cpp)

# Recording, replay and the viewer, checked by independent tools from npm
# (tests/js, installed into the build tree by launch_scripts/test.sh).
foreach(f package.json package-lock.json mcap_check.mjs foxglove_check.mjs view_check.mjs)
  configure_file(js/${f} ${CMAKE_BINARY_DIR}/js/${f} COPYONLY)
endforeach()
rp_integration_test(record_view_test integration/record_view_test.cpp)

# DDS Security: rogue participants against a secure run.
rp_integration_test(rogue_test integration/rogue_test.cpp)
rp_integration_test(chaos_test integration/chaos_test.cpp)

# Noise and repeatability (issue 17).
rp_integration_test(repeat_test integration/repeat_test.cpp)

# The campaign's table tool (Python): resuming from a campaign.csv.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME campaign_table_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/campaign_table_test.py
          ${PROJECT_SOURCE_DIR}/launch_scripts/campaign_table.py)

# The repeatability and noise-sweep table tools (Python), on made-up campaigns.
add_test(NAME noise_tables_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/noise_tables_test.py
          ${PROJECT_SOURCE_DIR}/launch_scripts)
