# The processes' logic as nodes with no DDS in them (one library per role, each
# linking only what its role may know), and the DDS driver that runs a node in a process.
add_library(gs_node_base STATIC machine.cpp drop_log.cpp roll.cpp control_gate.cpp link_wire.cpp state_file.cpp)
# The wire types and topics are plain headers; the vendor backends are not linked.
target_include_directories(gs_node_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/transport/include)
target_link_libraries(gs_node_base PUBLIC gs_link PRIVATE gs_warnings)

function(gs_node_library name)
  add_library(gs_node_${name} STATIC ${ARGN})
  target_link_libraries(gs_node_${name} PUBLIC gs_node_base PRIVATE gs_warnings)
endfunction()
gs_node_library(env_server env_server_node.cpp run_results.cpp)
target_link_libraries(gs_node_env_server PUBLIC gs_world gs_sim gs_config PRIVATE gs_cli gs_model_folder)
gs_node_library(guide guide_node.cpp copies_state_file.cpp)
target_link_libraries(gs_node_guide PUBLIC gs_guide gs_modes)
gs_node_library(proxy proxy_node.cpp channel_state_file.cpp)
target_link_libraries(gs_node_proxy PUBLIC gs_link gs_modes)
# The scout's node: what a scout may know. Never the world (checked with core's blind libraries).
gs_node_library(scout scout_node.cpp)
target_link_libraries(gs_node_scout PUBLIC gs_scout gs_agent gs_modes)
# A scout's learner when it trains (launch/run --train): the DQN, LibTorch in the .cpp only;
# gs-scout loads it as a plugin (libgs_scout_learner.so, beside the programs) only with
# --train, so a scout that acts starts without LibTorch.
gs_node_library(learner dqn_scout_learner.cpp)
target_link_libraries(gs_node_learner PUBLIC gs_config PRIVATE gs_dqn gs_model_folder ${TORCH_LIBRARIES})
set_target_properties(gs_node_learner gs_node_base PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(gs_scout_learner MODULE scout_learner_plugin.cpp)
target_link_libraries(gs_scout_learner PRIVATE gs_node_learner gs_warnings)
set_target_properties(gs_scout_learner PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS gs_scout_learner LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/guidescout COMPONENT runtime)
# ... and what the gs-scout program links (its closure is checked at configure time).
set(GS_BLIND_LIBRARIES ${GS_BLIND_LIBRARIES} gs_node_base gs_node_scout gs_node_learner gs_scout_learner gs_model_folder gs_record gs_mcap gs_process
    gs-scout CACHE INTERNAL "libraries and programs that must not link gs_world")

# The DDS driver and what every process shares: options, log, signals.
add_library(gs_process STATIC process.cpp dds_driver.cpp)
target_link_libraries(gs_process PUBLIC gs_node_base gs_modes gs_config gs_cli gs_transport Threads::Threads
                      PRIVATE gs_record gs_warnings)

# One thin executable per process.
function(gs_process name folder)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/${folder}/main.cpp ${GS_PROCESS_${name}_SOURCES})
  target_link_libraries(${name} PRIVATE gs_process ${ARGN} gs_warnings)
endfunction()
set(GS_PROCESS_gs-env-server_SOURCES ${PROJECT_SOURCE_DIR}/env_server/journal.cpp)
gs_process(gs-env-server env_server gs_node_env_server)
gs_process(gs-guide guide gs_node_guide)
set(GS_PROCESS_gs-scout_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/learner_plugin.cpp)
gs_process(gs-scout scout gs_node_scout gs_model_folder ${CMAKE_DL_LIBS})
add_dependencies(gs-scout gs_scout_learner)
# Where an installed gs-scout finds the plugin, from its own folder.
file(RELATIVE_PATH gs_plugin_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/guidescout)
target_compile_definitions(gs-scout PRIVATE GS_INSTALLED_PLUGIN_DIR="${gs_plugin_from_bin}")
gs_process(gs-channel-proxy channel_proxy gs_node_proxy)
