# rp_view: a run in the browser, live or from a recording.

# The page (plain HTML, CSS, JavaScript: no build step, no CDN) built into
# the executable.
file(READ web/index.html RP_WEB_INDEX)
file(READ web/viewer.js RP_WEB_JS)
file(READ web/viewer.css RP_WEB_CSS)
configure_file(src/web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.css)

# Pure: the frames each page is sent.
add_library(rp_view_core STATIC src/frame_store.cpp)
target_include_directories(rp_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rp_view_core PRIVATE rp_options)

find_package(Threads REQUIRED)
# C++17: Debian's websocketpp 0.8.2 does not compile as C++20 (its
# destructors are written as template-ids). Its header stays inside this
# library; the interface (view_server.hpp) is plain C++17.
add_library(rp_view_server STATIC src/view_server.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
set_target_properties(rp_view_server PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(rp_view_server PRIVATE -Wall -Wextra)
target_link_libraries(rp_view_server PUBLIC rp_view_core Threads::Threads)

add_executable(rp_view src/view_main.cpp src/view_node.cpp)
target_link_libraries(rp_view PRIVATE rp_view_server rp_scene_cdr rp_options)
