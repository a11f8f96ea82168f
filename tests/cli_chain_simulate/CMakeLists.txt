# `flatarm simulate --robot`: the chain plant from the example robots, in-process.
if(NOT TARGET flatarm_cli_lib)
  return()
endif()

add_executable(test_cli_chain_simulate test_chain_simulate.cpp)
target_include_directories(test_cli_chain_simulate PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_cli_chain_simulate PRIVATE FLATARM_ROBOTS="${PROJECT_SOURCE_DIR}/examples/robots")
target_link_libraries(test_cli_chain_simulate PRIVATE flatarm_cli_lib flatarm_test_support)
gtest_discover_tests(test_cli_chain_simulate PROPERTIES LABELS "cli;sim")

# tools/chain-figures end to end (flat and rigid on the example robots, through gnuplot).
find_program(FLATARM_GNUPLOT gnuplot)
if(FLATARM_GNUPLOT)
  add_test(NAME cli_chain_simulate.figures
           COMMAND ${CMAKE_COMMAND} -E env FLATARM=$<TARGET_FILE:flatarm_cli>
                   ${PROJECT_SOURCE_DIR}/tools/chain-figures ${CMAKE_CURRENT_BINARY_DIR}/figures)
  set_tests_properties(cli_chain_simulate.figures PROPERTIES LABELS "cli;sim"
                       PASS_REGULAR_EXPRESSION "wrote .*chain-two-link.png and .*chain-six-joint.png")
endif()
