# flatarm_bench: latency distribution against the arithmetic floor, planning, batch, simulator.
# Measured with the build's own flags (Release: -O3 -DNDEBUG unless CMAKE_CXX_FLAGS adds more).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_cfg)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_cfg}}" FLATARM_BENCH_FLAGS)
configure_file(bench_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/bench_config.hpp @ONLY)

if(TARGET flatarm_sim)
  set(_bench_sim simulate_sim.cpp)
else()
  set(_bench_sim simulate_none.cpp)
endif()
add_executable(flatarm_bench main.cpp ${_bench_sim} chain.cpp)
target_include_directories(flatarm_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(flatarm_bench PRIVATE flatarm::flatarm flatarm_warnings)
if(TARGET flatarm_sim)
  target_link_libraries(flatarm_bench PRIVATE flatarm_sim)
endif()

# The elastic chain (chain.cpp): the example robots through flatarm_urdf (built with the CLI),
# KDL's rigid Newton-Euler beside it when liborocos-kdl-dev is installed.
find_package(orocos_kdl CONFIG QUIET)
if(TARGET flatarm_urdf)
  target_link_libraries(flatarm_bench PRIVATE flatarm_urdf)
  target_compile_definitions(flatarm_bench PRIVATE FLATARM_BENCH_CHAIN=1
                             FLATARM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
else()
  target_compile_definitions(flatarm_bench PRIVATE FLATARM_BENCH_CHAIN=0)
endif()
if(orocos_kdl_FOUND AND TARGET flatarm_urdf)
  target_include_directories(flatarm_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(flatarm_bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(flatarm_bench PRIVATE FLATARM_BENCH_KDL=1)
else()
  target_compile_definitions(flatarm_bench PRIVATE FLATARM_BENCH_KDL=0)
endif()
