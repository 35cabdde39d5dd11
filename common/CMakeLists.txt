# Pure libraries shared by several processes (no DDS).
add_library(rp_common STATIC
  src/geometry.cpp
  src/hop_log.cpp
  src/noise.cpp
  src/peer_watch.cpp
  src/pose_filter.cpp
  src/push_rule.cpp
  src/reachability.cpp
  src/scenario.cpp
  src/sender_check.cpp
  src/join_watch.cpp
  src/svg.cpp
  src/traffic.cpp)
target_include_directories(rp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_common PUBLIC Eigen3::Eigen spdlog::spdlog PRIVATE rp_options yaml-cpp)

# MCAP files (no DDS): the recorder's writer, replay's and the viewer's reader.
find_package(ZLIB REQUIRED)
find_library(RP_ZSTD_LIBRARY zstd REQUIRED)
add_library(rp_mcap STATIC src/mcap.cpp)
target_include_directories(rp_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_mcap PRIVATE rp_options ZLIB::ZLIB ${RP_ZSTD_LIBRARY})

# The DDS glue: participant from the XML profile, RAII endpoints, WaitSet,
# signal routing, per-topic byte accounting.
add_library(rp_dds STATIC
  src/participant.cpp
  src/stop_signal.cpp
  src/node_report.cpp)
target_include_directories(rp_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_dds PUBLIC rp_common rp_idl fastrtps fastcdr CLI11::CLI11 spdlog::spdlog PRIVATE rp_options)
target_compile_definitions(rp_dds PRIVATE RP_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/config/rigorpush_qos.xml"
                                          RP_DEFAULT_CERTS_DIR="${PROJECT_BINARY_DIR}/certs")
