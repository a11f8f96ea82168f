# The limit-aware plan options of `flatarm plan`/`simulate`: --min-time, --via, --waypoints.
add_executable(test_cli_planning test_min_time_cli.cpp test_via_cli.cpp)
target_link_libraries(test_cli_planning PRIVATE flatarm_cli_test_support)
gtest_discover_tests(test_cli_planning PROPERTIES LABELS cli)
