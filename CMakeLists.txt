cmake_minimum_required(VERSION 3.25)
project(flatarm VERSION 0.1.0 DESCRIPTION "Flatness feed-forward for a vertical flexible-joint arm"
        LANGUAGES CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One option per component. The header-only core flatarm::flatarm is always there; the C API has
# no dependency beyond it, so it is on by default also when flatarm is a subproject.
option(FLATARM_BUILD_SIM "Build the CVODE reference simulator flatarm::sim and the comparison study (SUNDIALS)"
       ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_CAPI "Build the C API flatarm::c" ON)
option(FLATARM_BUILD_CLI "Build the flatarm command line (needs FLATARM_BUILD_SIM, CLI11, toml++)"
       ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_TESTS "Build the tests of the components that are built" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_BENCH "Build the benchmark flatarm_bench" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_BUILD_EXAMPLES "Build the examples in examples/" ${PROJECT_IS_TOP_LEVEL})
option(FLATARM_INSTALL "Generate the install rules (headers, libraries, CMake package, pkg-config)" ON)

if(FLATARM_BUILD_CLI AND NOT FLATARM_BUILD_SIM)
  message(FATAL_ERROR "FLATARM_BUILD_CLI=ON needs FLATARM_BUILD_SIM=ON: `flatarm simulate` and "
                      "`flatarm compare` run the simulator. Without SUNDIALS configure with "
                      "-DFLATARM_BUILD_SIM=OFF -DFLATARM_BUILD_CLI=OFF (the core and the C API still build).")
endif()

# C for the C API's tests and examples (the library itself is C++).
if(FLATARM_BUILD_CAPI)
  enable_language(C)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Header-only real-time core: Eigen only.
add_library(flatarm INTERFACE)
add_library(flatarm::flatarm ALIAS flatarm)
target_include_directories(flatarm INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flatarm INTERFACE Eigen3::Eigen)
target_compile_features(flatarm INTERFACE cxx_std_17)
# flatarm::batch: the core plus SLEEF's vectorised sin/cos for batch.hpp when SLEEF is there.
include(cmake/flatarm_batch.cmake)

# Warnings for the project's own targets (not exported: link it as
# $<BUILD_INTERFACE:flatarm_warnings> from an installed library). Eigen comes in as a system
# include through its imported target.
add_library(flatarm_warnings INTERFACE)
target_compile_options(flatarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

# The compiled components (sim, compare, capi, cli), in dependency order.
add_subdirectory(src)

if(FLATARM_INSTALL)
  include(cmake/install.cmake)
endif()
if(FLATARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLATARM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLATARM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
