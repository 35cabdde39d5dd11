add_library(rp_physics_core STATIC
  src/physics_world.cpp
  src/lockstep_barrier.cpp)
target_include_directories(rp_physics_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_physics_core PUBLIC rp_common PRIVATE rp_options box2d::box2d)

add_library(rp_physics_node STATIC
  src/physics_node.cpp)
target_link_libraries(rp_physics_node PUBLIC rp_physics_core rp_dds PRIVATE rp_options)

add_executable(rp_physics src/main.cpp)
target_link_libraries(rp_physics PRIVATE rp_physics_node rp_options)
