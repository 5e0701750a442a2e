# The DDS transport seam (include/gs/transport) and its two vendor backends, both
# built into every binary; the vendor is picked per process (open_participant).
#
#   gs_idl_fastdds     fastddsgen's C++ types of idl/guidescout.idl (fastdds_gen/)
#   gs_idl_cyclonedds  idlc's C types of the same IDL (idl_cyclonedds/)
#   gs_transport_fastdds, gs_transport_cyclonedds   one backend each, linking only
#                      its own vendor's generated types (both headers are guidescout.h)
#   gs_transport       open_participant, choose_vendor: what the rest of the code links
set(GS_IDL ${PROJECT_SOURCE_DIR}/idl/guidescout.idl)

# --- Fast DDS types: generated at build time, without TypeObjects (Cyclone would
# reject Fast's TYPE_INFORMATION and never match).
find_program(GS_FASTDDSGEN fastddsgen REQUIRED)
set(fast_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds_gen)
set(fast_gen_sources ${fast_gen_dir}/guidescout.cxx ${fast_gen_dir}/guidescoutPubSubTypes.cxx)
set(fast_gen_headers ${fast_gen_dir}/guidescout.h ${fast_gen_dir}/guidescoutPubSubTypes.h)
add_custom_command(
  OUTPUT ${fast_gen_sources} ${fast_gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fast_gen_dir}
  COMMAND ${GS_FASTDDSGEN} -replace -d ${fast_gen_dir} ${GS_IDL}
  DEPENDS ${GS_IDL}
  COMMENT "fastddsgen idl/guidescout.idl"
  VERBATIM)
add_library(gs_idl_fastdds STATIC ${fast_gen_sources})  # generated: no gs_warnings
target_include_directories(gs_idl_fastdds SYSTEM PUBLIC ${fast_gen_dir})
target_link_libraries(gs_idl_fastdds PUBLIC fastrtps fastcdr)

# --- Cyclone DDS types: idlc_generate writes into the current binary dir and returns
# an INTERFACE target carrying the .c, so it lives in its own directory and is
# compiled into exactly one static library (gs_idl_cyclonedds).
add_subdirectory(idl_cyclonedds)

# --- Backends and the seam.
function(gs_transport_backend vendor)
  add_library(gs_transport_${vendor} STATIC ${ARGN})
  target_include_directories(gs_transport_${vendor} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                            ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(gs_transport_${vendor} PRIVATE gs_idl_${vendor} gs_warnings)
endfunction()
gs_transport_backend(fastdds fastdds/participant.cpp)
target_link_libraries(gs_transport_fastdds PRIVATE fastrtps fastcdr)
gs_transport_backend(cyclonedds cyclonedds/participant.cpp)
target_link_libraries(gs_transport_cyclonedds PRIVATE CycloneDDS::ddsc)

add_library(gs_transport STATIC src/factory.cpp)
target_include_directories(gs_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gs_transport PRIVATE gs_transport_fastdds gs_transport_cyclonedds gs_warnings)

# Fast DDS's WriterProxy::get_thread_id, cached (see the file): its object goes into
# every executable that links the transport, not into an archive, where nothing of
# ours would reference it and the linker would leave it out.
add_library(gs_fastdds_thread_id OBJECT fastdds/writer_proxy_thread_id.cpp)
target_link_libraries(gs_fastdds_thread_id PRIVATE gs_warnings)
target_link_libraries(gs_transport INTERFACE $<TARGET_OBJECTS:gs_fastdds_thread_id>)
