# Installs the header-only package into a scratch prefix, then builds and runs a separate
# project that finds it with find_package(flatarm) — the way a user's project consumes it.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_build ${CMAKE_CURRENT_BINARY_DIR}/project-build)
add_test(NAME consumer.install
         COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_prefix})
add_test(NAME consumer.configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${_build} -G ${CMAKE_GENERATOR}
                 -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_BUILD_TYPE=Release)
add_test(NAME consumer.build COMMAND ${CMAKE_COMMAND} --build ${_build})
add_test(NAME consumer.run COMMAND ${_build}/consumer)
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP consumer_installed LABELS consumer)
set_tests_properties(consumer.configure PROPERTIES FIXTURES_REQUIRED consumer_installed
                     FIXTURES_SETUP consumer_configured LABELS consumer)
set_tests_properties(consumer.build PROPERTIES FIXTURES_REQUIRED consumer_configured
                     FIXTURES_SETUP consumer_built LABELS consumer)
set_tests_properties(consumer.run PROPERTIES FIXTURES_REQUIRED consumer_built LABELS consumer
                     PASS_REGULAR_EXPRESSION "consumer: y\\(0.5\\) = 0.03 ok")
