# The core library, one static library per concept. Dependencies point one way:
#   base <- link <- scout <- agent   (a scout never links gs_world: it cannot see the state;
#                                     agent = the Eigen Q-network a deployed scout acts with)
#   base <- world
#   world, agent <- belief   (a belief-tracking scout runs a World of its own as a model,
#                             built only from decoded bits and its own actions)
#   link <- guide
#   world <- plan              (the floor: optimal and bounded joint plans, stepped through World)
#   all  <- sim                (the in-process wiring: training and fast evaluation)
# None of it knows DDS; none of its headers include LibTorch.
function(gs_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(gs_${name} STATIC ${ARG_SOURCES})
  target_include_directories(gs_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(gs_${name} PUBLIC ${ARG_DEPS} PRIVATE gs_warnings)
  # Position-independent, so the Python module (a shared object) can link them too.
  # Installed as guidescout::<name> (cmake/guidescoutConfig.cmake.in).
  set_target_properties(gs_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  install(TARGETS gs_${name} EXPORT guidescoutTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT development)
endfunction()

gs_core_library(base SOURCES base/src/geometry.cpp base/src/spec.cpp base/src/atomic_file.cpp)
gs_core_library(link DEPS gs_base fec::fec SOURCES
  link/src/bits.cpp link/src/crc.cpp link/src/checksum.cpp link/src/codec.cpp
  link/src/vote.cpp link/src/copy_policy.cpp link/src/channel.cpp
  link/src/compact.cpp link/src/convolutional.cpp link/src/viterbi_certificate.cpp
  link/src/viterbi_simd.cpp link/src/viterbi_avx2.cpp link/src/viterbi_avx512.cpp
  link/src/spreader.cpp link/src/coded_link.cpp)
# The one file built for AVX2 and the one built for AVX-512BW: the decoder calls into
# each only where the CPU has it (what they share is templates on file-local types,
# or plain code in viterbi_simd.cpp, so no symbol built with these flags is shared).
set_source_files_properties(link/src/viterbi_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(link/src/viterbi_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw")
gs_core_library(world DEPS gs_base SOURCES world/src/world.cpp)
gs_core_library(scout DEPS gs_link SOURCES scout/src/recoverer.cpp scout/src/voting_receiver.cpp scout/src/coded_receiver.cpp scout/src/scout.cpp)
gs_core_library(agent DEPS gs_scout Eigen3::Eigen SOURCES agent/src/tensor_file.cpp agent/src/q_network.cpp)
# belief: a scout's model of the world (it runs a World of its own, built from bits).
gs_core_library(belief DEPS gs_world gs_scout gs_agent SOURCES belief/src/belief_receiver.cpp)
# plan: what the best central planner with full information could do (the floor).
gs_core_library(plan DEPS gs_world SOURCES
  plan/src/placement.cpp plan/src/relaxation.cpp plan/src/prioritised.cpp plan/src/search.cpp
  plan/src/enumeration.cpp plan/src/floor.cpp plan/src/expert.cpp)
gs_core_library(guide DEPS gs_link SOURCES guide/src/guide.cpp)
gs_core_library(config DEPS gs_link gs_scout gs_agent yaml-cpp SOURCES config/src/map_reader.cpp config/src/config.cpp config/src/config_yaml.cpp config/src/config_equal.cpp)
gs_core_library(sim DEPS gs_world gs_guide gs_scout gs_agent gs_belief gs_config Threads::Threads SOURCES sim/src/session.cpp sim/src/evaluation.cpp
  sim/src/worker_pool.cpp sim/src/vector_session.cpp)

# Everything, for tools and tests (and guidescout::core for a project that installs it).
add_library(gs_core INTERFACE)
target_link_libraries(gs_core INTERFACE gs_base gs_link gs_world gs_guide gs_scout gs_agent gs_belief gs_sim gs_config gs_plan)
set_target_properties(gs_core PROPERTIES EXPORT_NAME core)
install(TARGETS gs_core gs_warnings EXPORT guidescoutTargets COMPONENT development)
