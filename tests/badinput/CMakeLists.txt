# Bad input: the library API (always), the real `flatarm` executable (when the CLI is built),
# and the replay of the fuzzers' seed corpus and kept crash inputs (built with the project's
# compiler, no libFuzzer needed; see fuzz/).
set(_fuzz ${PROJECT_SOURCE_DIR}/fuzz)

add_executable(test_badinput_api test_badinput_api.cpp)
target_link_libraries(test_badinput_api PRIVATE flatarm_test_support)
gtest_discover_tests(test_badinput_api TEST_PREFIX badinput. PROPERTIES LABELS badinput)

function(flatarm_fuzz_replay target)
  add_executable(fuzz_replay_${target} ${_fuzz}/fuzz_${target}.cpp ${_fuzz}/replay_main.cpp)
  target_include_directories(fuzz_replay_${target} PRIVATE ${_fuzz})
  target_link_libraries(fuzz_replay_${target} PRIVATE flatarm::flatarm flatarm_warnings ${ARGN})
  set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/replay_${target})
  file(MAKE_DIRECTORY ${_scratch})
  add_test(NAME badinput.fuzz_replay.${target}
           COMMAND fuzz_replay_${target} ${_fuzz}/corpus/${target} ${_fuzz}/regressions/${target}
           WORKING_DIRECTORY ${_scratch})
  set_tests_properties(badinput.fuzz_replay.${target} PROPERTIES LABELS "badinput;fuzz"
                       PASS_REGULAR_EXPRESSION "no crash")
endfunction()
flatarm_fuzz_replay(core)

# The executable target is flatarm_cli (output name `flatarm`); `flatarm` is the core library.
if(FLATARM_BUILD_CLI)
  flatarm_fuzz_replay(params flatarm_cli_lib)
  flatarm_fuzz_replay(cli flatarm_cli_lib)

  add_executable(test_badinput_cli test_badinput_cli.cpp run_cli.cpp)
  target_link_libraries(test_badinput_cli PRIVATE GTest::gtest GTest::gtest_main flatarm_warnings)
  target_compile_definitions(test_badinput_cli PRIVATE FLATARM_EXE="$<TARGET_FILE:flatarm_cli>")
  add_dependencies(test_badinput_cli flatarm_cli)
  gtest_discover_tests(test_badinput_cli TEST_PREFIX badinput. PROPERTIES LABELS badinput)

  # Output files and resources: signals mid-write, full device, file-size limit, names, memory.
  add_executable(test_badinput_output test_badinput_output.cpp run_cli.cpp)
  target_link_libraries(test_badinput_output PRIVATE flatarm::sim GTest::gtest GTest::gtest_main flatarm_warnings)
  target_compile_definitions(test_badinput_output PRIVATE FLATARM_EXE="$<TARGET_FILE:flatarm_cli>")
  add_dependencies(test_badinput_output flatarm_cli)
  gtest_discover_tests(test_badinput_output TEST_PREFIX badinput. PROPERTIES LABELS badinput)
endif()
