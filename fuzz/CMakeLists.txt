# libFuzzer targets (clang): launch_scripts/fuzz.sh builds and runs them.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE rp_common rp_options)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_samples fuzz_samples.cpp)
target_link_libraries(fuzz_samples PRIVATE rp_controller_boundary rp_physics_core rp_robot_boundary rp_planner_boundary rp_options)
target_link_options(fuzz_samples PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_samples PRIVATE RP_FUZZ_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/exp1_rectangle.yaml")

add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE rp_idl rp_options)
