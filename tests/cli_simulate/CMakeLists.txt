# `flatarm simulate`: in-process through flatarm::cli::run, and the real executable's statuses.

add_executable(test_cli_simulate test_simulate.cpp)
target_include_directories(test_cli_simulate PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(test_cli_simulate PRIVATE flatarm_cli_lib flatarm_test_support)
gtest_discover_tests(test_cli_simulate PROPERTIES LABELS sim)

function(flatarm_simulate_exe_test name)
  cmake_parse_arguments(T "" "ARGS;STATUS;STDOUT;STDERR;LINES" "" ${ARGN})
  add_test(NAME cli_simulate.exe.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flatarm_cli> "-DARGS=${T_ARGS}" -DSTATUS=${T_STATUS}
                   "-DSTDOUT=${T_STDOUT}" "-DSTDERR=${T_STDERR}" "-DLINES=${T_LINES}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cmake)
  set_tests_properties(cli_simulate.exe.${name} PROPERTIES LABELS "cli;sim")
endfunction()

flatarm_simulate_exe_test(paper_move ARGS "simulate|--to|0.06|--duration|1|--hold|1" STATUS 0 LINES 2002
  STDOUT "^t,theta,theta_dot,alpha,alpha_dot,y,voltage,y_ref,error\n0,0,0,"
  STDERR "max [|]error[|] = [0-9.]+e-1[0-9] rad.*CVODE [0-9]+ steps.*stick/slip switches 1 ")
flatarm_simulate_exe_test(bad_input ARGS "simulate|--to|0.06|--duration|1|--input|ramp" STATUS 2 STDOUT "^$"
  STDERR "--input")
flatarm_simulate_exe_test(solver_failure ARGS "simulate|--to|0.06|--duration|1|--plant-set|JL=1e300|--plant-set|Jh=1e-300"
  STATUS 1 STDOUT "^$" STDERR "solver failure: CVode failed [(]CV_CONV_FAILURE[)]: CVODE CVode: At t = ")

# tools/figures end to end (the CLI's CSV through gnuplot), into the build tree.
find_program(FLATARM_GNUPLOT gnuplot)
if(FLATARM_GNUPLOT)
  add_test(NAME cli_simulate.figures
           COMMAND ${CMAKE_COMMAND} -E env FLATARM=$<TARGET_FILE:flatarm_cli>
                   ${PROJECT_SOURCE_DIR}/tools/figures ${CMAKE_CURRENT_BINARY_DIR}/figures)
  set_tests_properties(cli_simulate.figures PROPERTIES LABELS "cli;sim"
                       PASS_REGULAR_EXPRESSION "wrote 7 PNG files")
endif()
