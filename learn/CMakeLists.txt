# The learners: the only libraries that include LibTorch (in .cpp files only).
# gs_dqn is one DQN learner and nothing of the world (a scout process that trains
# links it: it is among the blind libraries); gs_learn trains in one process.
add_library(gs_dqn STATIC src/mlp.cpp src/dqn.cpp)
target_include_directories(gs_dqn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gs_dqn PUBLIC gs_agent PRIVATE ${TORCH_LIBRARIES} gs_warnings)
set_target_properties(gs_dqn PROPERTIES POSITION_INDEPENDENT_CODE ON)  # in the scout's learner plugin
set(GS_BLIND_LIBRARIES ${GS_BLIND_LIBRARIES} gs_dqn CACHE INTERNAL "libraries that must not link gs_world")

add_library(gs_learn STATIC src/imitation.cpp src/noise_free_link.cpp src/step_pool.cpp src/trainer.cpp
  src/imitation_trainer.cpp)
target_link_libraries(gs_learn PUBLIC gs_dqn gs_agent gs_world gs_guide gs_plan gs_sim Threads::Threads
  PRIVATE ${TORCH_LIBRARIES} gs_warnings)
