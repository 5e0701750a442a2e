# Benchmarks write JSON under bench/results/: `cmake --build build --target bench`.
add_library(gs_bench_harness STATIC harness.cpp)
target_include_directories(gs_bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_bench_harness PRIVATE gs_cli gs_warnings)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE gs_core gs_bench_harness gs_warnings)
target_compile_definitions(core_bench PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")



add_executable(learn_bench learn_bench.cpp)
target_link_libraries(learn_bench PRIVATE gs_learn gs_config gs_bench_harness gs_warnings)
target_compile_definitions(learn_bench PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(bench
  COMMAND core_bench ${CMAKE_CURRENT_SOURCE_DIR}/results/core.json
  COMMAND learn_bench ${CMAKE_CURRENT_SOURCE_DIR}/results/learn.json --full
  DEPENDS core_bench learn_bench
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Running benchmarks (results in bench/results/)"
  USES_TERMINAL)

add_executable(dds_pingpong dds_pingpong.cpp)
target_link_libraries(dds_pingpong PRIVATE gs_transport gs_cli gs_warnings)
