# The chain's reference plant: energy of the free chain, N = 1 against the single-link plant,
# stick-slip at each motor, the rigid feed-forward, tracking of the chain feed-forward, errors.
foreach(_name energy single_link stick_slip rigid tracking errors)
  add_executable(test_sim_chain_${_name} test_${_name}.cpp)
  target_link_libraries(test_sim_chain_${_name} PRIVATE flatarm::sim flatarm_test_support)
  gtest_discover_tests(test_sim_chain_${_name} PROPERTIES LABELS sim)
endforeach()
