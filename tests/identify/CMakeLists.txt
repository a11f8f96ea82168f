# flatarm identify: parameter recovery from simulated recordings, the CLI's bad-data cases.
add_executable(identify_study study.cpp)
target_link_libraries(identify_study PRIVATE flatarm_identify flatarm_compare flatarm_warnings)

add_executable(test_identify_estimate test_estimate.cpp)
target_link_libraries(test_identify_estimate PRIVATE flatarm_identify flatarm_compare flatarm_test_support)
gtest_discover_tests(test_identify_estimate PROPERTIES LABELS identify)

if(TARGET flatarm_cli_test_support)
  add_executable(test_identify_cli test_cli.cpp)
  target_link_libraries(test_identify_cli PRIVATE flatarm_identify flatarm_cli_test_support)
  gtest_discover_tests(test_identify_cli PROPERTIES LABELS identify)
endif()

# The real executable: the experiment on stdout; a bad recording gives status 2 and no stdout
# (tests/cli/run_cli.cmake checks status, stdout, stderr and the line count).
if(TARGET flatarm_cli)
  function(identify_exe_test name args status lines stdout stderr)
    add_test(NAME cli.exe.${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flatarm_cli> "-DARGS=${args}" -DSTATUS=${status}
                     "-DSTDOUT=${stdout}" "-DSTDERR=${stderr}" "-DLINES=${lines}"
                     -P ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cmake)
    set_tests_properties(cli.exe.${name} PROPERTIES LABELS "cli;identify")
  endfunction()
  identify_exe_test(identify_experiment "identify|--experiment|--duration|1" 0 1001 "^t,voltage\n0,15\n0.001,15\n" "")
  identify_exe_test(identify_missing_file "identify|/nonexistent/recording.csv" 2 0 "" "cannot open")
  identify_exe_test(identify_record_missing_file "identify|--record|/nonexistent/experiment.csv" 2 0 ""
                    "cannot open")
endif()

# flatarm identify --record: the simulated recording, end to end.
if(TARGET flatarm_cli_test_support)
  add_executable(test_identify_record test_record.cpp)
  target_link_libraries(test_identify_record PRIVATE flatarm_identify flatarm_cli_test_support)
  gtest_discover_tests(test_identify_record PROPERTIES LABELS "identify;cli")
endif()
