# Tests of the `flatarm` command line: in-process through flatarm::cli::run, and a few through
# the real executable so that exit statuses and stdout are the real ones.

# run_cli() and parse_csv() (cli_test.hpp) for any area that tests a subcommand in-process.
add_library(flatarm_cli_test_support INTERFACE)
target_include_directories(flatarm_cli_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_cli_test_support INTERFACE flatarm_cli_lib flatarm_test_support)

add_executable(test_cli test_plan.cpp test_params.cpp test_errors.cpp test_range.cpp)
target_link_libraries(test_cli PRIVATE flatarm_cli_test_support)
gtest_discover_tests(test_cli PROPERTIES LABELS cli)

# cli.exe.<name>: runs the executable with ARGS ('|'-separated) and checks its status, stdout
# and stderr (see run_cli.cmake).
function(flatarm_cli_exe_test name)
  cmake_parse_arguments(T "" "ARGS;STATUS;STDOUT;STDERR;LINES;SHELL_REDIRECT" "" ${ARGN})
  add_test(NAME cli.exe.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flatarm_cli> "-DARGS=${T_ARGS}" -DSTATUS=${T_STATUS}
                   "-DSTDOUT=${T_STDOUT}" "-DSTDERR=${T_STDERR}" "-DLINES=${T_LINES}"
                   "-DSHELL_REDIRECT=${T_SHELL_REDIRECT}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(cli.exe.${name} PROPERTIES LABELS cli)
endfunction()

flatarm_cli_exe_test(paper_move ARGS "plan|--to|0.06|--duration|1|--rate|1000" STATUS 0 LINES 1002
  STDOUT "^t,y,y_dot,y_ddot,y_d3,y_d4,theta,theta_dot,alpha,alpha_dot,torque,voltage\n0,0,")
flatarm_cli_exe_test(help ARGS "--help" STATUS 0 STDOUT "Usage: flatarm")
flatarm_cli_exe_test(params ARGS "params" STATUS 0 STDOUT "\nKs = 1.61\n")
flatarm_cli_exe_test(bad_rate ARGS "plan|--to|0.06|--duration|1|--rate|0" STATUS 2 STDOUT "^$"
  STDERR "--rate")
flatarm_cli_exe_test(unknown_option ARGS "plan|--to|0.06|--duration|1|--speed|2" STATUS 2 STDOUT "^$"
  STDERR "--speed")
flatarm_cli_exe_test(bad_parameter ARGS "plan|--to|0.06|--duration|1|--set|Ks=0" STATUS 2 STDOUT "^$"
  STDERR "parameter Ks must be > 0")
# A write failing for lack of space is a resource failure: status 1.
flatarm_cli_exe_test(disk_full ARGS "plan|--to|0.06|--duration|1" SHELL_REDIRECT "/dev/full" STATUS 1
  STDERR "cannot write")
flatarm_cli_exe_test(disk_full_output ARGS "plan|--to|0.06|--duration|1|--output|/dev/full" STATUS 1
  STDOUT "^$" STDERR "--output '/dev/full': write failed")
flatarm_cli_exe_test(derived_out_of_range ARGS "plan|--to|0.06|--duration|1|--set|m=1e300|--set|h=1e10" STATUS 2
  STDOUT "^$" STDERR "m g h is out of range")
flatarm_cli_exe_test(derived_out_of_range_float
  ARGS "plan|--to|1|--duration|1|--scalar|float|--set|Jh=3e38" STATUS 2 STDOUT "^$"
  STDERR "feed-forward torque, current or voltage of the move overflows in float")
