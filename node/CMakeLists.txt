# What the four processes share: options, log, signals, inbox, readiness, frame packing, roll calls.
add_library(gs_node STATIC node.cpp link_wire.cpp drop_log.cpp roll.cpp control_gate.cpp)
target_include_directories(gs_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_node PUBLIC gs_sim gs_config gs_cli gs_transport Threads::Threads PRIVATE gs_warnings)

# One thin executable per process.
function(gs_process name folder)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/${folder}/main.cpp ${GS_PROCESS_${name}_SOURCES})
  target_link_libraries(${name} PRIVATE gs_node ${ARGN} gs_warnings)
endfunction()
set(GS_PROCESS_gs-env-server_SOURCES ${PROJECT_SOURCE_DIR}/env_server/journal.cpp)
gs_process(gs-env-server env_server gs_world)
gs_process(gs-guide guide gs_guide)
gs_process(gs-scout scout gs_scout gs_agent)
gs_process(gs-channel-proxy channel_proxy gs_link)
