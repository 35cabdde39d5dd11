add_executable(rp_scenario_check scenario_check.cpp)
target_link_libraries(rp_scenario_check PRIVATE rp_common CLI11::CLI11 rp_options)

add_executable(rp_traffic traffic.cpp)
target_link_libraries(rp_traffic PRIVATE rp_dds rp_options)

add_executable(rp_plan_request plan_request.cpp)
target_link_libraries(rp_plan_request PRIVATE rp_dds rp_options)
