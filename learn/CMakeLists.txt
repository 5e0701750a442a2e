# The learner: the only library that includes LibTorch (in .cpp files only).
add_library(gs_learn STATIC src/mlp.cpp src/dqn.cpp src/imitation.cpp src/noise_free_link.cpp src/step_pool.cpp src/trainer.cpp
  src/imitation_trainer.cpp)
target_include_directories(gs_learn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gs_learn PUBLIC gs_agent gs_world gs_guide gs_plan gs_sim Threads::Threads PRIVATE ${TORCH_LIBRARIES} gs_warnings)
