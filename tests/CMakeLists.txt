find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (EXPECT_NEAR_REL, seeded random cases, the reference plant RHS).
add_library(flatarm_test_support INTERFACE)
target_include_directories(flatarm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(flatarm_test_support INTERFACE flatarm::flatarm flatarm_warnings GTest::gtest
                                                     GTest::gtest_main)

# Links the counting operator new; see alloc_counter.hpp.
add_library(flatarm_alloc_counter STATIC support/alloc_counter.cpp)
target_include_directories(flatarm_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(flatarm_alloc_counter PRIVATE flatarm_warnings)

# One folder per area; each holds its own CMakeLists.txt.
file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _areas)
foreach(_area IN LISTS _areas)
  if(NOT _area STREQUAL "support" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
