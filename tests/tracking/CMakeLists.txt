#Closed - loop tracking : the controller's design, the hold-aware sample, the sampled loop on the
#CVODE plant and the mismatch targets.
add_executable(tracking_grid tracking_grid.cpp)
    target_link_libraries(tracking_grid PRIVATE flatarm::sim flatarm::flatarm flatarm_warnings)

add_executable(test_tracker test_tracker.cpp)
target_link_libraries(test_tracker PRIVATE flatarm_test_support flatarm_alloc_counter)
gtest_discover_tests(test_tracker PROPERTIES LABELS core)

# The real-time contract: the tracker builds and runs without exceptions and RTTI.
add_executable(rt_tracker rt_tracker.cpp)
target_link_libraries(rt_tracker PRIVATE flatarm::flatarm flatarm_warnings)
target_compile_options(rt_tracker PRIVATE -fno-exceptions -fno-rtti)
add_test(NAME tracking.no_exceptions_no_rtti COMMAND rt_tracker)
set_tests_properties(tracking.no_exceptions_no_rtti PROPERTIES LABELS core)

add_executable(test_tracking_loop test_tracking_loop.cpp)
target_link_libraries(test_tracking_loop PRIVATE flatarm::sim flatarm_test_support)
gtest_discover_tests(test_tracking_loop PROPERTIES LABELS sim TIMEOUT 120)

if(TARGET flatarm_cli_lib)
  add_executable(test_tracking_cli test_tracking_cli.cpp)
  target_include_directories(test_tracking_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_link_libraries(test_tracking_cli PRIVATE flatarm_cli_lib flatarm_test_support)
  gtest_discover_tests(test_tracking_cli PROPERTIES LABELS cli)
endif()

if(TARGET flatarm_c)
  add_executable(test_tracker_capi test_tracker_capi.cpp)
  target_link_libraries(test_tracker_capi PRIVATE flatarm::c flatarm_test_support)
  gtest_discover_tests(test_tracker_capi PROPERTIES LABELS capi)
endif()

if(TARGET flatarm_c)
  enable_language(C)
  add_executable(c_tracker c_tracker.c)
  target_link_libraries(c_tracker PRIVATE flatarm::c flatarm_warnings m)
  set_target_properties(c_tracker PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                             LINKER_LANGUAGE CXX)
  add_test(NAME tracking.c_program COMMAND c_tracker)
  set_tests_properties(tracking.c_program PROPERTIES LABELS capi)
endif()
