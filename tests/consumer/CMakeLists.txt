# The installed package as users see it:
#  consumer.*      install this build into a scratch prefix, then build and run a separate project
#                  (project/) that finds it with find_package(flatarm COMPONENTS sim c) and links
#                  flatarm::flatarm, flatarm::sim and flatarm::c;
#  consumer.make*  the C library through pkg-config (flatarm-c.pc) from a plain Makefile
#                  (examples/c-makefile);
#  nosundials.*    the core and the C API configured, built and installed with the simulator and
#                  the CLI off and SUNDIALS, CLI11 and toml++ unavailable, and the consumer built
#                  against that tree (asking it for flatarm::sim fails with a clear message).
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_build ${CMAKE_CURRENT_BINARY_DIR}/project-build)
set(_tools -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
           "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
if(CMAKE_C_COMPILER)
  list(APPEND _tools -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} "-DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}")
endif()

# flatarm_test_chain(TEST...): each test needs the one before it (fixture <test>_done).
function(flatarm_test_chain)
  set(_previous "")
  foreach(_test IN LISTS ARGN)
    if(_previous)
      set_property(TEST ${_test} APPEND PROPERTY FIXTURES_REQUIRED ${_previous}_done)
    endif()
    set_property(TEST ${_test} APPEND PROPERTY FIXTURES_SETUP ${_test}_done)
    set(_previous ${_test})
  endforeach()
endfunction()

add_test(NAME consumer.install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_prefix})
add_test(NAME consumer.configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${_build} ${_tools}
                 -DCMAKE_PREFIX_PATH=${_prefix} -DCONSUMER_SIM=${FLATARM_BUILD_SIM}
                 -DCONSUMER_C=${FLATARM_BUILD_CAPI})
add_test(NAME consumer.build COMMAND ${CMAKE_COMMAND} --build ${_build})
flatarm_test_chain(consumer.install consumer.configure consumer.build)
add_test(NAME consumer.run COMMAND ${_build}/consumer)
set_tests_properties(consumer.run PROPERTIES PASS_REGULAR_EXPRESSION "consumer: y\\(0.5\\) = 0.03 ok")
set(_runs consumer.run)
if(FLATARM_BUILD_SIM)
  add_test(NAME consumer.run_sim COMMAND ${_build}/consumer_sim)
  set_tests_properties(consumer.run_sim PROPERTIES PASS_REGULAR_EXPRESSION "consumer_sim: .* ok")
  list(APPEND _runs consumer.run_sim)
endif()
if(FLATARM_BUILD_CAPI)
  add_test(NAME consumer.run_c COMMAND ${_build}/consumer_c)
  set_tests_properties(consumer.run_c PROPERTIES PASS_REGULAR_EXPRESSION "consumer_c: .* ok")
  list(APPEND _runs consumer.run_c)

  # pkg-config + plain Makefile, against the same install tree.
  find_program(FLATARM_MAKE NAMES make gmake)
  find_program(FLATARM_PKG_CONFIG pkg-config)
  if(FLATARM_MAKE AND FLATARM_PKG_CONFIG)
    set(_make_out ${CMAKE_CURRENT_BINARY_DIR}/make-build)
    add_test(NAME consumer.make
             COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
                     ${FLATARM_MAKE} -B -f ${PROJECT_SOURCE_DIR}/examples/c-makefile/Makefile OUT=${_make_out}
                     PKG_CONFIG=${FLATARM_PKG_CONFIG} CC=${CMAKE_C_COMPILER})
    set_tests_properties(consumer.make PROPERTIES FIXTURES_REQUIRED consumer.install_done
                         FIXTURES_SETUP consumer.make_done LABELS consumer)
    add_test(NAME consumer.make_run COMMAND ${_make_out}/move)
    set_tests_properties(consumer.make_run PROPERTIES FIXTURES_REQUIRED consumer.make_done LABELS consumer
                         PASS_REGULAR_EXPRESSION "move: 1001 samples, .* ok")
  endif()
endif()
set_tests_properties(${_runs} PROPERTIES FIXTURES_REQUIRED consumer.build_done)
set_tests_properties(consumer.install consumer.configure consumer.build ${_runs} PROPERTIES LABELS consumer)

# Without SUNDIALS (and without CLI11 and toml++): only the core and the C API. Tests, bench and
# examples are off, so this builds one library; ccache, when the main build uses it, is passed on.
set(_ns ${CMAKE_CURRENT_BINARY_DIR}/nosundials)
add_test(NAME nosundials.configure
         COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${_ns}/build ${_tools}
                 -DFLATARM_BUILD_SIM=OFF -DFLATARM_BUILD_CLI=OFF -DFLATARM_BUILD_CAPI=ON
                 -DFLATARM_BUILD_TESTS=OFF -DFLATARM_BUILD_BENCH=OFF -DFLATARM_BUILD_EXAMPLES=OFF
                 -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON
                 -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON)
add_test(NAME nosundials.build COMMAND ${CMAKE_COMMAND} --build ${_ns}/build)
add_test(NAME nosundials.install COMMAND ${CMAKE_COMMAND} --install ${_ns}/build --prefix ${_ns}/prefix)
add_test(NAME nosundials.consumer_configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${_ns}/project-build ${_tools}
                 -DCMAKE_PREFIX_PATH=${_ns}/prefix -DCONSUMER_SIM=OFF -DCONSUMER_C=ON)
add_test(NAME nosundials.consumer_build COMMAND ${CMAKE_COMMAND} --build ${_ns}/project-build)
flatarm_test_chain(nosundials.configure nosundials.build nosundials.install nosundials.consumer_configure
                   nosundials.consumer_build)
add_test(NAME nosundials.consumer_run COMMAND ${_ns}/project-build/consumer)
add_test(NAME nosundials.consumer_run_c COMMAND ${_ns}/project-build/consumer_c)
set_tests_properties(nosundials.consumer_run PROPERTIES PASS_REGULAR_EXPRESSION "consumer: y\\(0.5\\) = 0.03 ok")
set_tests_properties(nosundials.consumer_run_c PROPERTIES PASS_REGULAR_EXPRESSION "consumer_c: .* ok")
set_tests_properties(nosundials.consumer_run nosundials.consumer_run_c PROPERTIES
                     FIXTURES_REQUIRED nosundials.consumer_build_done)
# The package names the missing component instead of failing somewhere inside.
add_test(NAME nosundials.no_sim_component
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${_ns}/project-build-sim ${_tools}
                 -DCMAKE_PREFIX_PATH=${_ns}/prefix -DCONSUMER_SIM=ON -DCONSUMER_C=OFF)
set_tests_properties(nosundials.no_sim_component PROPERTIES FIXTURES_REQUIRED nosundials.install_done
                     PASS_REGULAR_EXPRESSION "component 'sim' is not installed")
set_tests_properties(nosundials.configure nosundials.build nosundials.install nosundials.consumer_configure
                     nosundials.consumer_build nosundials.consumer_run nosundials.consumer_run_c
                     nosundials.no_sim_component PROPERTIES LABELS "consumer;nosundials")
