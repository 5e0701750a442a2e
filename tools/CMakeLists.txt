# What every program shares: its command line, its main, and its JSON files
# (cli/json_file.h, the one place JSON is laid out, written and read, with nlohmann).
add_library(gs_cli STATIC cli/cli.cpp cli/main_guard.cpp cli/json_file.cpp)
target_include_directories(gs_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_cli PUBLIC nlohmann_json::nlohmann_json PRIVATE gs_config gs_base gs_warnings)
target_compile_definitions(gs_cli PRIVATE GS_VERSION="${PROJECT_VERSION}")

add_executable(gsctl gsctl/main.cpp gsctl/frame_command.cpp gsctl/live_commands.cpp)
target_link_libraries(gsctl PRIVATE gs_cli gs_link gs_transport gs_warnings)
target_compile_definitions(gsctl PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(gs_plot STATIC plot/svg_plot.cpp)
target_include_directories(gs_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_plot PUBLIC gs_base PRIVATE gs_warnings)

# The model folder's files, written alike by gs-train and by a training run's processes.
add_library(gs_model_folder STATIC model_folder/model_folder.cpp)
target_include_directories(gs_model_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_model_folder PUBLIC gs_agent gs_config gs_plot PRIVATE gs_cli gs_base gs_warnings)
# Linked into the scout's learner plugin (node/): position independent, as the core is.
set_target_properties(gs_model_folder gs_plot gs_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(gs-train gs-train/main.cpp)
target_link_libraries(gs-train PRIVATE gs_learn gs_config gs_cli gs_model_folder gs_warnings)

add_executable(gs-eval gs-eval/main.cpp)
target_link_libraries(gs-eval PRIVATE gs_sim gs_config gs_cli gs_plot gs_warnings)

add_executable(gs-sweep gs-sweep/main.cpp gs-sweep/grid.cpp gs-sweep/training.cpp gs-sweep/report.cpp
                        gs-sweep/local_backend.cpp gs-sweep/slurm_backend.cpp gs-sweep/slurm.cpp)
target_link_libraries(gs-sweep PRIVATE gs_sim gs_config gs_cli gs_plot gs_model_folder gs_warnings)

add_executable(gs-floor gs-floor/main.cpp)
target_link_libraries(gs-floor PRIVATE gs_plan gs_config gs_cli gs_warnings)
