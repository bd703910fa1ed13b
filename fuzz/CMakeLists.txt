# libFuzzer harnesses (option TESSERA_FUZZ, built by scripts/fuzz with
# clang). The project's libraries must carry the same sanitizers and the
# fuzzer's coverage instrumentation, so scripts/fuzz sets
# -fsanitize=fuzzer-no-link,address,undefined in CMAKE_CXX_FLAGS for the
# whole build directory; only the harnesses link libFuzzer's main().
# Declared here for the cache's description; the top-level CMakeLists.txt
# includes this folder only when it is ON, so it is OFF unless asked for.
option(TESSERA_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESSERA_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(tessera_fuzzer name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

tessera_fuzzer(deck_reader tessera_io)
tessera_fuzzer(deck_to_mesh tessera_io tessera_mesher)
