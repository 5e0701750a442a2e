# The core library, one static library per concept. Dependencies point one way:
#   base <- link <- scout <- agent   (a scout never links gs_world: it cannot see the state;
#                                     agent = the Eigen Q-network a deployed scout acts with)
#   base <- rules                    (the world's rules on a state one places: no reset from a seed)
#   rules <- world                   (World = the rules + reset(seed), the draw of an episode's state)
#   rules, agent <- belief   (a belief-tracking scout runs the rules as a model, on states
#                             placed only from decoded bits and its own actions)
#   link <- guide
#   guide, scout, agent, belief, config <- modes   (each end of a mode's link; no World)
#   world <- plan              (the floor: optimal and bounded joint plans, stepped through World)
#   all  <- sim                (the in-process wiring: training and fast evaluation)
# None of it knows DDS; none of its headers include LibTorch. A scout is blind by
# construction: gs_scout, gs_agent, gs_belief and gs_modes never link gs_world, so
# nothing that builds a scout holds World::reset (checked below and by the
# Core.ScoutLibrariesAreBlind test).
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
# rules: the grid world's state and what the rules do to it (place, step, observe,
# render); world: the same with reset(seed). Headers gs/world/rules.h and
# gs/world/world.h, in folders of their own: linking gs_rules does not even put
# world.h on the include path.
gs_core_library(rules DEPS gs_base SOURCES rules/src/rules.cpp)
gs_core_library(world DEPS gs_rules SOURCES world/src/world.cpp)
gs_core_library(scout DEPS gs_link SOURCES scout/src/recoverer.cpp scout/src/voting_receiver.cpp scout/src/coded_receiver.cpp scout/src/scout.cpp)
gs_core_library(agent DEPS gs_scout Eigen3::Eigen SOURCES agent/src/tensor_file.cpp agent/src/q_network.cpp)
# The safetensors header is JSON, read and written with nlohmann (header-only; PRIVATE,
# but a static library's private dependency is still named in the exported targets,
# so cmake/guidescoutConfig.cmake.in finds it for a consumer).
target_link_libraries(gs_agent PRIVATE nlohmann_json::nlohmann_json)
# belief: a scout's model of the world (it runs the rules on states built from bits).
gs_core_library(belief DEPS gs_rules gs_scout gs_agent SOURCES belief/src/belief_receiver.cpp)
# plan: what the best central planner with full information could do (the floor).
gs_core_library(plan DEPS gs_world SOURCES
  plan/src/placement.cpp plan/src/relaxation.cpp plan/src/prioritised.cpp plan/src/search.cpp
  plan/src/enumeration.cpp plan/src/floor.cpp plan/src/expert.cpp)
gs_core_library(guide DEPS gs_link SOURCES guide/src/guide.cpp)
gs_core_library(config DEPS gs_link gs_scout gs_agent yaml-cpp SOURCES config/src/map_reader.cpp config/src/config.cpp config/src/config_yaml.cpp config/src/config_equal.cpp)
# modes: the evaluation modes and each end of their links (header gs/sim/modes.h, in a
# folder of its own: the processes build their ends from it; a scout links it, not sim).
gs_core_library(modes DEPS gs_guide gs_scout gs_agent gs_belief gs_config SOURCES modes/src/modes.cpp)
gs_core_library(sim DEPS gs_world gs_modes gs_guide gs_scout gs_agent gs_belief gs_config Threads::Threads SOURCES
  sim/src/session.cpp sim/src/evaluation.cpp sim/src/worker_pool.cpp sim/src/vector_session.cpp)

# Blind by construction: what a scout links never reaches gs_world (the link closure,
# here at configure time; tests/CMakeLists.txt also checks the built archives for
# World::reset). GS_BLIND_LIBRARIES: the libraries a scout process may be built from.
set(GS_BLIND_LIBRARIES gs_base gs_link gs_rules gs_scout gs_agent gs_belief gs_config gs_guide gs_modes
    CACHE INTERNAL "core libraries that must not link gs_world")
function(gs_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(t IN_LIST seen OR NOT TARGET ${t})
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(deps "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(d ${t} LINK_LIBRARIES)
      if(d)
        list(APPEND deps ${d})
      endif()
    endif()
    get_target_property(d ${t} INTERFACE_LINK_LIBRARIES)
    if(d)
      list(APPEND deps ${d})
    endif()
    foreach(dep ${deps})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      list(APPEND todo ${dep})
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
function(gs_check_blind_closure)
  foreach(lib ${GS_BLIND_LIBRARIES})
    gs_link_closure(${lib} closure)
    foreach(seeing gs_world gs_sim gs_plan gs_learn)
      if(seeing IN_LIST closure)
        message(FATAL_ERROR "${lib} links ${seeing}, so the world (its link closure: ${closure}); what a scout "
                            "links must not be able to draw a world from a seed")
      endif()
    endforeach()
  endforeach()
endfunction()
# At the end of the top-level CMakeLists.txt: a dependency added anywhere in the project counts.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL gs_check_blind_closure)

# Everything, for tools and tests (and guidescout::core for a project that installs it).
add_library(gs_core INTERFACE)
target_link_libraries(gs_core INTERFACE gs_base gs_link gs_rules gs_world gs_guide gs_scout gs_agent gs_belief gs_modes gs_sim
                      gs_config gs_plan)
set_target_properties(gs_core PROPERTIES EXPORT_NAME core)
install(TARGETS gs_core gs_warnings EXPORT guidescoutTargets COMPONENT development)
