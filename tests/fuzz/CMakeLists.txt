# libFuzzer targets with ASan and UBSan, built by clang on their own (scripts/fuzz):
# the frame decoder and the wire frame unpacker, the vote/check/recover path, the
# YAML config loader, the coded frame (gather, Viterbi, compact decode), the MCAP reader with
# the wire types' JSON decoders (record/), and gs-view's Foxglove session (what a WebSocket
# client sends, view/). They compile the sources directly.
cmake_minimum_required(VERSION 3.22)
project(guidescout_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB core_sources CONFIGURE_DEPENDS ${root}/core/base/src/*.cpp ${root}/core/link/src/*.cpp ${root}/core/scout/src/*.cpp
     ${root}/core/config/src/*.cpp ${root}/core/agent/src/*.cpp)
add_library(fuzz_core STATIC ${core_sources} ${root}/node/link_wire.cpp)
# The SIMD trellises get their instruction sets as in core/CMakeLists.txt (chosen at run time).
set_source_files_properties(${root}/core/link/src/viterbi_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(${root}/core/link/src/viterbi_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw")
target_include_directories(fuzz_core PUBLIC ${root}/core/base/include ${root}/core/link/include
                           ${root}/core/scout/include ${root}/core/config/include ${root}/core/agent/include
                           ${root}/transport/include ${root}/node)
find_library(FEC_LIBRARY NAMES libfec.a fec REQUIRED)  # the convolutional code's Viterbi decoder
find_path(FEC_INCLUDE_DIR fec.h REQUIRED)
target_include_directories(fuzz_core PUBLIC ${FEC_INCLUDE_DIR})
target_link_libraries(fuzz_core PUBLIC yaml-cpp Eigen3::Eigen ${FEC_LIBRARY})
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
target_compile_options(fuzz_core PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_core PUBLIC -fsanitize=address,undefined)
# record/'s reader and JSON decoders: no DDS, nlohmann's header only.
add_library(fuzz_record STATIC ${root}/record/src/mcap_reader.cpp ${root}/record/src/mcap_writer.cpp
            ${root}/record/src/wire_json.cpp)
target_include_directories(fuzz_record PUBLIC ${root}/record/include ${root}/transport/include)
target_compile_options(fuzz_record PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_record PUBLIC -fsanitize=address,undefined)
add_executable(fuzz_mcap_reader mcap_reader_fuzz.cpp)
target_link_libraries(fuzz_mcap_reader PRIVATE fuzz_record)
target_compile_options(fuzz_mcap_reader PRIVATE ${sanitizers} -fsanitize=fuzzer)
target_link_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer)
foreach(target frame_decoder vote_recover config_loader coded_frame)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_core)
  target_compile_options(fuzz_${target} PRIVATE ${sanitizers} -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# view/'s Foxglove session: what a WebSocket client may send gs-view.
find_package(nlohmann_json REQUIRED)
add_executable(fuzz_foxglove_session foxglove_session_fuzz.cpp ${root}/view/src/foxglove.cpp)
target_include_directories(fuzz_foxglove_session PRIVATE ${root}/view/include)
target_link_libraries(fuzz_foxglove_session PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(fuzz_foxglove_session PRIVATE ${sanitizers} -fsanitize=fuzzer)
target_link_options(fuzz_foxglove_session PRIVATE -fsanitize=fuzzer,address,undefined)
