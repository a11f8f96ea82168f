# The C API: same numbers as the C++ generator, bad input rejected, and usable from C.

add_executable(test_capi test_capi.cpp)
target_link_libraries(test_capi PRIVATE flatarm::c flatarm_test_support flatarm_alloc_counter)
gtest_discover_tests(test_capi PROPERTIES LABELS capi)

add_executable(capi_c_program c_program.c)
target_link_libraries(capi_c_program PRIVATE flatarm::c flatarm_warnings m)
set_target_properties(capi_c_program PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                LINKER_LANGUAGE CXX)
add_test(NAME capi.c_program COMMAND capi_c_program)
set_tests_properties(capi.c_program PROPERTIES LABELS capi)
