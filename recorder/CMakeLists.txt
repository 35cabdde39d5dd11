# Recording and replay of runs (MCAP), and the scene every picture of a run
# is drawn from.

# The IDL text, every DDS channel's schema in a recording: generated into
# the build tree so the recorder carries the IDL it was built with.
file(READ ${PROJECT_SOURCE_DIR}/idl/rigorpush.idl RP_IDL_TEXT)
configure_file(src/idl_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/idl_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/rigorpush.idl)

# Pure: no DDS.
add_library(rp_scene_core STATIC
  src/scene.cpp
  src/recording.cpp
  src/replay_schedule.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/idl_text.cpp)
target_include_directories(rp_scene_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_scene_core PUBLIC rp_mcap rp_controller_core nlohmann_json::nlohmann_json PRIVATE rp_options)

# CDR bytes <-> the generated types, and samples -> the scene (no participant).
add_library(rp_scene_cdr STATIC src/scene_cdr.cpp src/taps.cpp)
target_link_libraries(rp_scene_cdr PUBLIC rp_scene_core rp_dds PRIVATE rp_options)

add_executable(rp_record src/record_main.cpp src/record_node.cpp)
target_link_libraries(rp_record PRIVATE rp_scene_cdr rp_options)

add_executable(rp_replay src/replay_main.cpp src/replay_node.cpp)
target_link_libraries(rp_replay PRIVATE rp_scene_cdr rp_options)
