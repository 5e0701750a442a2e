# view/: the live view. gs_view is the Foxglove WebSocket protocol (no sockets) and its
# server on civetweb (HTTP and WebSocket on one port); gs-view binds it to the run's topics.
# Debian's civetweb CMake package also names the civetweb program (another package), so the
# header and the library are found directly.
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
add_library(gs_view STATIC src/foxglove.cpp src/view_server.cpp)
target_include_directories(gs_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gs_view PRIVATE ${CIVETWEB_INCLUDE_DIR})
target_link_libraries(gs_view PRIVATE ${CIVETWEB_LIBRARY} nlohmann_json::nlohmann_json Threads::Threads gs_warnings)

set(gs_view_page ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp)
add_custom_command(OUTPUT ${gs_view_page}
                   COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/page/index.html -DOUT=${gs_view_page}
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
                   COMMENT "Embedding the gs-view page")
add_executable(gs-view gs-view/main.cpp ${gs_view_page})
target_link_libraries(gs-view PRIVATE gs_view gs_record gs_process gs_cli gs_warnings)
