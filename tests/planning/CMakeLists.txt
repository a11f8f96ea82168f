# Limit-aware planning: minimum time under limits, replanning, via-point sequences.
foreach(_name min_time cell_bound replan sequence trajectories)
  add_executable(test_planning_${_name} test_${_name}.cpp)
  target_link_libraries(test_planning_${_name} PRIVATE flatarm_test_support flatarm_alloc_counter)
  gtest_discover_tests(test_planning_${_name} PROPERTIES LABELS planning)
endforeach()

# min_time, replan and sequence build without exceptions and RTTI.
add_executable(planning_rt_build rt_build.cpp)
target_link_libraries(planning_rt_build PRIVATE flatarm::flatarm flatarm_warnings)
target_compile_options(planning_rt_build PRIVATE -fno-exceptions -fno-rtti)
add_test(NAME planning.no_exceptions_no_rtti COMMAND planning_rt_build)
set_tests_properties(planning.no_exceptions_no_rtti PROPERTIES LABELS planning)
