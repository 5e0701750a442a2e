# record/: MCAP recording and replay. gs_mcap is the file format alone (no DDS, no
# JSON); gs_record adds the wire types as JSON and the run's topic list; the two
# programs bind them to DDS through the transport seam.

add_library(gs_mcap STATIC src/mcap_writer.cpp src/mcap_reader.cpp)
target_include_directories(gs_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gs_mcap PRIVATE gs_warnings)

# The wire structs are plain C++ (transport/include holds them); no DDS is linked.
add_library(gs_record STATIC src/wire_json.cpp src/run_topics.cpp src/audit.cpp src/tap.cpp)
target_include_directories(gs_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/transport/include)
target_link_libraries(gs_record PUBLIC gs_mcap PRIVATE nlohmann_json::nlohmann_json gs_warnings)

add_executable(gs-record gs-record/main.cpp gs-record/recording.cpp gs-record/merge.cpp gs-record/live.cpp)
target_link_libraries(gs-record PRIVATE gs_record gs_process gs_cli gs_base gs_warnings)
add_executable(gs-replay gs-replay/main.cpp)
target_link_libraries(gs-replay PRIVATE gs_record gs_process gs_cli gs_warnings)
