# The elastic chain: core (Newton-Euler in Taylor arithmetic) against KDL, SymPy and finite
# differences, the URDF reader, the N = 1 chain against the single link, and the real-time
# build. KDL (liborocos-kdl-dev) and urdfdom are test-only dependencies here.

# The real-time contract for the chain generator.
add_executable(chain_rt_build chain_rt_build.cpp)
target_link_libraries(chain_rt_build PRIVATE flatarm::flatarm flatarm_warnings)
target_compile_options(chain_rt_build PRIVATE -fno-exceptions -fno-rtti)
add_test(NAME chain.no_exceptions_no_rtti COMMAND chain_rt_build)
set_tests_properties(chain.no_exceptions_no_rtti PROPERTIES LABELS chain)

# The SymPy derivation behind sympy_two_link.hpp is current.
find_program(FLATARM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FLATARM_SYSTEM_PYTHON)
  add_test(NAME derivation.chain2 COMMAND ${FLATARM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/derivation/chain2.py)
  set_tests_properties(derivation.chain2 PROPERTIES LABELS "derivation;chain" PASS_REGULAR_EXPRESSION
                                                    "derivation: [0-9]+ passed, 0 failed")
endif()

# The rest reads the example robots through flatarm_urdf (built with the CLI, src/urdf).
if(NOT TARGET flatarm_urdf)
  return()
endif()
find_package(orocos_kdl CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)

add_executable(test_chain test_chain_kdl.cpp test_chain_model.cpp test_chain_sympy.cpp test_chain_urdf.cpp)
target_include_directories(test_chain SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_chain PRIVATE flatarm_test_support flatarm_alloc_counter flatarm_urdf
                                         urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_compile_definitions(test_chain PRIVATE FLATARM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
gtest_discover_tests(test_chain PROPERTIES LABELS chain)
