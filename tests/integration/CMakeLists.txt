# Integration tests, labelled `integration`: the DDS transport seam, both vendors and
# every writer/reader vendor pair, in one process on loopback (launch/dds/*.xml). One
# GoogleTest executable per *_test.cpp; every test uses its own DDS domain id, so ctest
# may run them in parallel.
set(gs_integration_env
  "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/launch/dds/cyclone_lo.xml"
  "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/launch/dds/fastdds_lo.xml")

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gs_transport GTest::gtest_main gs_warnings)
  gtest_discover_tests(${name} TEST_LIST ${name}_TESTS PROPERTIES LABELS integration TIMEOUT 60
                       DISCOVERY_TIMEOUT 60)
  # ENVIRONMENT is a list, which gtest_discover_tests's PROPERTIES splits apart: set
  # it from a ctest include that runs after the discovered tests are defined.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_environment.cmake
       "set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT \"${gs_integration_env}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_environment.cmake)
endforeach()
# transport_test plays a foreign Fast DDS writer that sends malformed samples.
target_link_libraries(transport_test PRIVATE fastrtps fastcdr)
# dds_driver_test runs a node on the DDS driver.
target_link_libraries(dds_driver_test PRIVATE gs_process)
# wire_idl_test reads the IDL (no DDS): idl/guidescout.idl against wire.h's field tables.
target_compile_definitions(wire_idl_test PRIVATE GS_IDL_FILE="${PROJECT_SOURCE_DIR}/idl/guidescout.idl")
