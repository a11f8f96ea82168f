add_executable(test_edge test_edge.cpp)
target_link_libraries(test_edge PRIVATE flatarm_test_support)
gtest_discover_tests(test_edge TEST_PREFIX edge. PROPERTIES LABELS edge)
