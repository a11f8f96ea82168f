# libFuzzer targets. A separate project so the default (gcc) build never needs clang:
#   cmake -S fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build/fuzz
# or just tools/fuzz. Everything, the flatarm sources included, is built with ASan + UBSan and
# libFuzzer coverage, so a bug anywhere below the entry point is found.
cmake_minimum_required(VERSION 3.25)
project(flatarm_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(_san "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
string(APPEND CMAKE_CXX_FLAGS " ${_san} -fsanitize=fuzzer-no-link")
string(APPEND CMAKE_EXE_LINKER_FLAGS " ${_san}")

# The flatarm tree with the CLI (its TOML loader and argument handling are fuzzed) and the
# simulator it needs; no tests, bench, examples, C API or install rules.
set(FLATARM_BUILD_SIM ON)
set(FLATARM_BUILD_CLI ON)
set(FLATARM_BUILD_CAPI OFF)
set(FLATARM_BUILD_TESTS OFF)
set(FLATARM_BUILD_BENCH OFF)
set(FLATARM_BUILD_EXAMPLES OFF)
set(FLATARM_INSTALL OFF)
add_subdirectory(.. flatarm EXCLUDE_FROM_ALL)
# clang warns about things gcc does not; a new clang-only warning in someone's file must not
# stop the fuzzers from building (tools/lint is where warnings are enforced).
set_property(TARGET flatarm_warnings APPEND PROPERTY INTERFACE_COMPILE_OPTIONS -Wno-error)

enable_testing()
function(flatarm_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE flatarm::flatarm flatarm_warnings)
  string(REPLACE "fuzz_" "" _short ${name})
  # Replays the seed corpus and the kept crash inputs (no fuzzing) as a test.
  add_test(NAME fuzz.${_short}.replay
           COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_short}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_short})
endfunction()

flatarm_fuzzer(fuzz_core)
if(TARGET flatarm_cli_lib)
  # The parameter files alone: builds without the commands (tools/fuzz --short builds it and
  # fuzz_core only).
  flatarm_fuzzer(fuzz_params)
  target_link_libraries(fuzz_params PRIVATE flatarm_cli_io)
  flatarm_fuzzer(fuzz_cli)
  target_link_libraries(fuzz_cli PRIVATE flatarm_cli_lib)
endif()
