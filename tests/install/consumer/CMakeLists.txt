# A project of someone else's that uses an installed guidescout: find_package, link
# guidescout::sim, run an evaluation of the shipped FindingTreat model.
cmake_minimum_required(VERSION 3.22)
project(guidescout_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(guidescout 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE guidescout::sim)
