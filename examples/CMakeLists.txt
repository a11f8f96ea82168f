# Examples built with the project (FLATARM_BUILD_EXAMPLES): the README's C++ tour and the C
# program of examples/c-makefile (which the plain Makefile there builds against an install
# tree). examples/firmware is a project of its own (tools/firmware-check builds it).
add_executable(example_tour tour/tour.cpp)
target_link_libraries(example_tour PRIVATE flatarm::flatarm flatarm_warnings)

if(FLATARM_BUILD_CAPI)
  add_executable(example_c_move c-makefile/move.c)
  target_link_libraries(example_c_move PRIVATE flatarm::c flatarm_warnings m)
  set_target_properties(example_c_move PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endif()

if(FLATARM_BUILD_TESTS)
  # The tour's midpoint row: y = 0.03 exactly (the move is symmetric), 8.4 V of Coulomb friction.
  add_test(NAME examples.tour COMMAND example_tour)
  set_tests_properties(examples.tour PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION " 0.50   0.030000 [ 0-9.-]+ 8\\.[4-9][0-9]+\n")
  if(FLATARM_BUILD_CAPI)
    add_test(NAME examples.c_move COMMAND example_c_move)
    set_tests_properties(examples.c_move PROPERTIES LABELS examples
                         PASS_REGULAR_EXPRESSION "move: 1001 samples, .* ok")
  endif()
endif()
