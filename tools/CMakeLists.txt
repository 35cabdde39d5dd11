add_executable(rp_scenario_check scenario_check.cpp)
target_link_libraries(rp_scenario_check PRIVATE rp_common CLI11::CLI11 rp_options)

add_executable(rp_traffic traffic.cpp)
target_link_libraries(rp_traffic PRIVATE rp_dds rp_options)

# A physics probe (no DDS): does a heavy push's force add up from its rest layout?
add_executable(rp_column_probe column_probe.cpp)
target_link_libraries(rp_column_probe PRIVATE rp_controller_core rp_robot_core rp_physics_core CLI11::CLI11 rp_options)

add_executable(rp_plan_request plan_request.cpp)
target_link_libraries(rp_plan_request PRIVATE rp_dds rp_options)

# Scenario generator core: pure (scenario loader + planner), unit-tested.
add_library(rp_scenario_gen_core STATIC src/scenario_gen.cpp)
target_include_directories(rp_scenario_gen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_scenario_gen_core PUBLIC rp_planner_core PRIVATE rp_options)

add_executable(rp_scenario_gen scenario_gen.cpp)
target_link_libraries(rp_scenario_gen PRIVATE rp_scenario_gen_core CLI11::CLI11 rp_options)

add_executable(rp_mcap_info mcap_info.cpp)
target_link_libraries(rp_mcap_info PRIVATE rp_mcap CLI11::CLI11 rp_options)

add_executable(rp_postmortem postmortem.cpp)
target_link_libraries(rp_postmortem PRIVATE rp_controller_core CLI11::CLI11 rp_options)
