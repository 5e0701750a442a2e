# The deterministic simulator: every node of a run in one process, on a simulated
# clock and network, seeded; and gs-simulate, which explores its schedules.
add_library(gs_simulate STATIC simulation.cpp simulation_loop.cpp network.cpp faults.cpp invariants.cpp reference.cpp
            batch.cpp)
target_include_directories(gs_simulate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_simulate PUBLIC gs_node_env_server gs_node_guide gs_node_proxy gs_node_scout gs_sim gs_config
                      PRIVATE gs_warnings)

add_executable(gs-simulate gs-simulate/main.cpp)
target_link_libraries(gs-simulate PRIVATE gs_simulate gs_cli gs_warnings)
