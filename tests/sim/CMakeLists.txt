# The reference simulator: feed-forward tracking, open-loop falls (Fig. 5, 6), stick-slip,
# energy, the plant equations against an independent RHS, and the error paths.
foreach(_name tracking open_loop energy stick_slip breakaway stream plant errors input)
  add_executable(test_sim_${_name} test_${_name}.cpp)
  target_link_libraries(test_sim_${_name} PRIVATE flatarm::sim flatarm_test_support)
  gtest_discover_tests(test_sim_${_name} PROPERTIES LABELS sim)
endforeach()
