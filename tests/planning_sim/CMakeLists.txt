# Replanning checked in the CVODE plant (flatarm::sim).
add_executable(test_planning_sim_replan test_replan_sim.cpp)
target_link_libraries(test_planning_sim_replan PRIVATE flatarm_test_support flatarm::sim)
gtest_discover_tests(test_planning_sim_replan PROPERTIES LABELS planning)
