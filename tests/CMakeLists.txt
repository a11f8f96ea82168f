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

# One folder per area, each with its own CMakeLists.txt; an area is added only when the component
# it tests is built.
# The header-only core (always).
add_subdirectory(core)
add_subdirectory(edge)
add_subdirectory(planning)
add_subdirectory(derivation)
add_subdirectory(chain)      # the N-joint chain; against KDL and the URDF examples when flatarm_urdf is built
add_subdirectory(bench)      # batch evaluation; the flatarm_bench smoke test with FLATARM_BUILD_BENCH
add_subdirectory(badinput)   # the library API; the CLI's half when the CLI is built
# Install tree, consumer project, pkg-config + Makefile build, SUNDIALS-free configure.
if(FLATARM_INSTALL)
  add_subdirectory(consumer)
endif()
if(FLATARM_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(planning_sim)
  add_subdirectory(sim_chain)  # the N-joint chain's reference plant
endif()
if(FLATARM_BUILD_CAPI)
  add_subdirectory(capi)
  add_subdirectory(firmware)  # examples/firmware: cross build, QEMU, bit-exact with the host
endif()
if(FLATARM_BUILD_CLI)
  add_subdirectory(cli)
  add_subdirectory(cli_planning)
  add_subdirectory(cli_simulate)
  add_subdirectory(cli_chain)
  add_subdirectory(cli_chain_simulate)
  add_subdirectory(firmware_chain)  # the two-joint chain on the Cortex-M4F under QEMU
endif()
if(FLATARM_BUILD_SIM)
  add_subdirectory(compare)  # the library; `flatarm compare` too when the CLI is built
  add_subdirectory(identify) # the estimator; `flatarm identify` too when the CLI is built
  add_subdirectory(tracking) # the tracking controller, its sampled loop, C API and CLI
endif()
