# Unit tests, labelled `unit`: one GoogleTest executable per *_test.cpp; those
# under unit/ link the core only, learn/ also the LibTorch learner, node/ the
# processes' shared code, record/ the MCAP library.
include(GoogleTest)
function(gs_unit_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE gs_core ${ARGN} GTest::gtest_main gs_warnings)
    target_compile_definitions(${name} PRIVATE GS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               GS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
    gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()
gs_unit_tests(unit)
# These two read and write JSON (gs-eval's rows, the cases handed to PyTorch) with nlohmann.
target_link_libraries(evaluation_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(pytorch_interop_test PRIVATE nlohmann_json::nlohmann_json)
gs_unit_tests(learn gs_learn)
gs_unit_tests(node gs_process gs_node_env_server gs_node_guide gs_node_scout gs_node_proxy)
gs_unit_tests(record gs_record nlohmann_json::nlohmann_json)
gs_unit_tests(view gs_view nlohmann_json::nlohmann_json)
# Training in the nodes (the processes' logic, no DDS) against gs-train's Trainer.
gs_unit_tests(train gs_learn gs_node_env_server gs_node_guide gs_node_scout gs_node_proxy gs_node_learner
              gs_model_folder)
target_include_directories(train_wired_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/node)
# The env server's journal is its own, not node's: its test compiles it in.
target_sources(journal_test PRIVATE ${PROJECT_SOURCE_DIR}/env_server/journal.cpp)
target_include_directories(journal_test PRIVATE ${PROJECT_SOURCE_DIR}/env_server)
# Blind by construction: no archive a scout may be built from (GS_BLIND_LIBRARIES,
# core/CMakeLists.txt) defines or calls World's members (World::reset above all).
# GS_BLIND_LIBRARIES also holds the scout's node and the gs-scout program (node/CMakeLists.txt).
set(gs_blind_archives "")
foreach(lib ${GS_BLIND_LIBRARIES})
  list(APPEND gs_blind_archives $<TARGET_FILE:${lib}>)
endforeach()
add_test(NAME Core.ScoutLibrariesAreBlind
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DWORLD=$<TARGET_FILE:gs_world> "-DARCHIVES=${gs_blind_archives}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/unit/blind_archives.cmake)
set_tests_properties(Core.ScoutLibrariesAreBlind PROPERTIES LABELS unit TIMEOUT 60)
add_subdirectory(integration)
add_subdirectory(system)
add_subdirectory(simulate)

# The Python module (python/): each tests/python/*_test.py is one test, run by
# Debian's python3 on the build tree's package (PYTHONPATH=build/python).
file(GLOB gs_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/*_test.py)
foreach(test ${gs_python_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME Python.${name} COMMAND ${Python3_EXECUTABLE} ${test} ${PROJECT_BINARY_DIR}/bin)
  set_tests_properties(Python.${name} PROPERTIES LABELS unit TIMEOUT 300
                       ENVIRONMENT PYTHONPATH=${PROJECT_BINARY_DIR}/python)
endforeach()

# cmake --install as another project sees it: programs with --help and --version, and a
# consumer project built against the installed library with find_package(guidescout).
add_test(NAME Install.ConsumerProjectAndProgramsWork COMMAND ${Python3_EXECUTABLE}
         ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.py ${PROJECT_BINARY_DIR})
set_tests_properties(Install.ConsumerProjectAndProgramsWork PROPERTIES LABELS integration TIMEOUT 300)
