cmake_minimum_required(VERSION 3.25)
project(flatarm VERSION 0.1.0 DESCRIPTION "Flatness feed-forward for a vertical flexible-joint arm"
        LANGUAGES CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLATARM_BUILD_CLI "Build the simulator and the flatarm command line" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_TOOLS "Build the tools (fuzzers, firmware check)" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Header-only real-time core: Eigen only.
add_library(flatarm INTERFACE)
add_library(flatarm::flatarm ALIAS flatarm)
target_include_directories(flatarm INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flatarm INTERFACE Eigen3::Eigen)
target_compile_features(flatarm INTERFACE cxx_std_17)

# Warnings for the project's own targets (not exported). Eigen comes in as a system include
# through its imported target.
add_library(flatarm_warnings INTERFACE)
target_compile_options(flatarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

include(cmake/install.cmake)

if(FLATARM_BUILD_CLI)
  add_subdirectory(src)
endif()
if(FLATARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLATARM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLATARM_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
