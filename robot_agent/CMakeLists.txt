add_library(rp_robot_core STATIC
  src/robot_brain.cpp)
target_include_directories(rp_robot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_robot_core PUBLIC rp_common PRIVATE rp_options)

add_library(rp_robot_node STATIC
  src/robot_node.cpp)
target_link_libraries(rp_robot_node PUBLIC rp_robot_core rp_dds PRIVATE rp_options)

add_executable(rp_robot src/main.cpp)
target_link_libraries(rp_robot PRIVATE rp_robot_node rp_options)
