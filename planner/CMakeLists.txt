add_library(rp_planner_core STATIC
  src/planner.cpp)
target_include_directories(rp_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_planner_core PUBLIC rp_common PRIVATE rp_options)

add_library(rp_planner_node STATIC
  src/planner_node.cpp)
target_link_libraries(rp_planner_node PUBLIC rp_planner_core rp_dds PRIVATE rp_options)

add_executable(rp_planner src/main.cpp)
target_link_libraries(rp_planner PRIVATE rp_planner_node rp_options)
