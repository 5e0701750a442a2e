# idlc's C types of idl/guidescout.idl, generated into this directory's binary dir.
# The INTERFACE target idlc_generate returns carries guidescout.c as a source: it is
# linked PRIVATE into this one static library only, or every target linking it would
# compile its own copy ("multiple definition of gs_idl_LinkFrame_desc").
idlc_generate(TARGET gs_idl_cyclonedds_gen FILES ${GS_IDL} WARNINGS no-implicit-extensibility)
add_library(gs_idl_cyclonedds STATIC)  # generated: no gs_warnings
target_link_libraries(gs_idl_cyclonedds PRIVATE gs_idl_cyclonedds_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(gs_idl_cyclonedds SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR})
