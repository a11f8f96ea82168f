# flatarm identify: parameter recovery from simulated recordings, the CLI's bad-data cases.
add_executable(identify_study study.cpp)
target_link_libraries(identify_study PRIVATE flatarm_identify flatarm_compare flatarm_warnings)

add_executable(test_identify_estimate test_estimate.cpp)
target_link_libraries(test_identify_estimate PRIVATE flatarm_identify flatarm_test_support)
gtest_discover_tests(test_identify_estimate PROPERTIES LABELS identify)

if(TARGET flatarm_cli_test_support)
  add_executable(test_identify_cli test_cli.cpp)
  target_link_libraries(test_identify_cli PRIVATE flatarm_identify flatarm_cli_test_support)
  gtest_discover_tests(test_identify_cli PROPERTIES LABELS identify)
endif()
