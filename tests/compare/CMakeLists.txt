# The comparison study (src/compare): shapers, metrics, strategies on the plant; `flatarm compare`.
foreach(_name shaper metrics strategies)
  add_executable(test_compare_${_name} test_${_name}.cpp)
  target_link_libraries(test_compare_${_name} PRIVATE flatarm_compare flatarm_test_support)
  gtest_discover_tests(test_compare_${_name} PROPERTIES LABELS compare)
endforeach()

# `flatarm compare` in-process (needs the CLI's test helpers).
if(FLATARM_BUILD_CLI)
  add_executable(test_compare_cli test_cli.cpp)
  target_link_libraries(test_compare_cli PRIVATE flatarm_cli_test_support)
  gtest_discover_tests(test_compare_cli PROPERTIES LABELS compare)
endif()
