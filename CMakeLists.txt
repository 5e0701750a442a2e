cmake_minimum_required(VERSION 3.22)
project(guidescout VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program in one folder: build/bin/gs-eval, build/bin/gs-scout, ...
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache when present: a rebuild after a checkout costs seconds, not minutes.
find_program(GS_CCACHE ccache)
if(GS_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${GS_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GS_CCACHE}")
endif()

# Off by default, so that an installed build runs on any x86-64 (the Viterbi decoder
# picks AVX2 or AVX-512 at run time either way); scripts/build turns it on, and the
# benchmarks' figures are measured with it: Eigen is 2-3x slower without.
option(GS_NATIVE "Tune for this CPU (-march=native)" OFF)
include(GNUInstallDirs)

# Every dependency, found the same way; each comes from a Debian 12 package
# (scripts/install-deps.sh).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(Torch REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# Debian's python3 (with python3-torch and numpy): a machine may put another first on PATH.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
# libfec (Phil Karn's FEC library, Debian's libfec-dev) ships a library and a header
# but no CMake or pkg-config file. The shared one: its static archive is not
# position-independent, and the Python module links the core into a shared object.
find_library(FEC_LIBRARY NAMES fec REQUIRED)
find_path(FEC_INCLUDE_DIR fec.h REQUIRED)
add_library(fec::fec UNKNOWN IMPORTED)
set_target_properties(fec::fec PROPERTIES IMPORTED_LOCATION ${FEC_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${FEC_INCLUDE_DIR})

# Warnings for our own targets only (generated and third-party code is exempt).
add_library(gs_warnings INTERFACE)
target_compile_options(gs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(GS_NATIVE)
  target_compile_options(gs_warnings INTERFACE -march=native)
endif()

enable_testing()

add_subdirectory(core)
add_subdirectory(learn)
add_subdirectory(transport)
add_subdirectory(node)
add_subdirectory(simulate)
add_subdirectory(tools)
add_subdirectory(record)
add_subdirectory(view)
add_subdirectory(python)
add_subdirectory(bench)
add_subdirectory(tests)

# cmake --install: the programs (component runtime), the core's static libraries and
# headers with exported targets guidescout::<name> and a package config (development),
# and the Python package (python). find_package(guidescout) then works from the prefix.
include(CMakePackageConfigHelpers)
install(EXPORT guidescoutTargets NAMESPACE guidescout:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidescout
        COMPONENT development)
configure_package_config_file(cmake/guidescoutConfig.cmake.in ${PROJECT_BINARY_DIR}/guidescoutConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidescout)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/guidescoutConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/guidescoutConfig.cmake ${PROJECT_BINARY_DIR}/guidescoutConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidescout COMPONENT development)
install(TARGETS gs-env-server gs-guide gs-scout gs-channel-proxy gs-eval gs-train gs-sweep gs-floor gsctl gs-record gs-replay gs-simulate gs-view
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
