# The Python module `guidescout`: the C++ extension guidescout._core (pybind11)
# and the package's Python files, laid out in build/python/guidescout so that
# PYTHONPATH=build/python imports it from the build tree; `cmake --install` puts
# the same folder (with the shipped models) in python3's dist-packages.
set(GS_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/guidescout)

pybind11_add_module(gs_python_core MODULE NO_EXTRAS src/module.cpp src/batch_policy.cpp)
target_link_libraries(gs_python_core PRIVATE gs_sim gs_config gs_warnings)
target_compile_definitions(gs_python_core PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(gs_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${GS_PYTHON_PACKAGE})

file(GLOB GS_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/guidescout/*.py)
set(GS_PYTHON_COPIES)
foreach(source ${GS_PYTHON_FILES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${GS_PYTHON_PACKAGE}/${name} DEPENDS ${source}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${GS_PYTHON_PACKAGE}/${name})
  list(APPEND GS_PYTHON_COPIES ${GS_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(gs_python ALL DEPENDS gs_python_core ${GS_PYTHON_COPIES})

# Debian's python3 finds /usr/local/lib/python3.X/dist-packages (the default prefix).
set(GS_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/guidescout
    CACHE PATH "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS gs_python_core LIBRARY DESTINATION ${GS_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ${GS_PYTHON_FILES} DESTINATION ${GS_PYTHON_INSTALL_DIR} COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models DESTINATION ${GS_PYTHON_INSTALL_DIR} COMPONENT python)
