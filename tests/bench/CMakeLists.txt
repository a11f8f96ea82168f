# Batch evaluation (include/flatarm/batch.hpp) and a smoke test of flatarm_bench.
add_executable(test_batch test_batch.cpp)
target_link_libraries(test_batch PRIVATE flatarm_test_support flatarm_alloc_counter)
gtest_discover_tests(test_batch PROPERTIES LABELS bench)

# The bench's --quick run writes complete JSON with finite numbers (no timing thresholds).
# Without the simulator library (FLATARM_BUILD_CLI=OFF) its two figures may be null.
if(FLATARM_BUILD_BENCH)
  set(_nullable "")
  if(NOT TARGET flatarm_sim)
    set(_nullable "simulate_paper_ms,simulate_paper_steps")
  endif()
  if(NOT TARGET flatarm_urdf)  # the chain's figures need the URDF reader (built with the CLI)
    string(APPEND _nullable ",chain1_sample_ns,chain2_sample_ns,chain6_sample_ns,chain6_float_sample_ns,kdl6_rne_ns")
  endif()
  add_test(NAME bench.quick_json
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:flatarm_bench>
                   -DJSON=${CMAKE_CURRENT_BINARY_DIR}/bench_quick.json -DNULLABLE=${_nullable}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.cmake)
  set_tests_properties(bench.quick_json PROPERTIES LABELS bench TIMEOUT 60 RUN_SERIAL TRUE)
endif()
