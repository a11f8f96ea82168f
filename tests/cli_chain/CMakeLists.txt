# `flatarm plan --robot ... --joints ...`: the chain's CSV contract, the paper's arm as a URDF
# against the single-link plan, and bad input (exit 2, nothing written).
if(NOT TARGET flatarm_cli_lib)
  return()
endif()
add_executable(test_cli_chain test_cli_chain.cpp)
target_link_libraries(test_cli_chain PRIVATE flatarm_cli_test_support flatarm_urdf)
target_compile_definitions(test_cli_chain PRIVATE FLATARM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
gtest_discover_tests(test_cli_chain PROPERTIES LABELS "cli;chain")
