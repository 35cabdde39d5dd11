add_library(rp_robot_core STATIC
  src/seek.cpp
  src/drive.cpp
  src/behaviors/at_point.cpp
  src/behaviors/taxiing.cpp
  src/behaviors/avoiding.cpp
  src/behaviors/repositioning.cpp
  src/behaviors/reorientation.cpp
  src/behaviors/realignment.cpp
  src/behaviors/pushing.cpp
  src/behaviors/rotating.cpp
  src/behaviors/waiting.cpp
  src/robot_brain.cpp
  src/lockstep_follower.cpp)
target_include_directories(rp_robot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_robot_core PUBLIC rp_common PRIVATE rp_options)

# Samples <-> core types (generated types only, no middleware): fuzzed.
add_library(rp_robot_boundary STATIC src/boundary.cpp)
target_link_libraries(rp_robot_boundary PUBLIC rp_robot_core rp_idl PRIVATE rp_options)

add_library(rp_robot_node STATIC
  src/robot_node.cpp)
target_link_libraries(rp_robot_node PUBLIC rp_robot_boundary rp_dds PRIVATE rp_options)

add_executable(rp_robot src/main.cpp)
target_link_libraries(rp_robot PRIVATE rp_robot_node rp_options)
