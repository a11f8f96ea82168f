# The Cortex-M4F firmware example, a project of its own (tools/firmware-check builds it):
#   cmake -S examples/firmware -B <build> -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake
# Configured without the toolchain file it builds the host program that runs the same
# computation (host/main.c), for the bit-exact comparison.
cmake_minimum_required(VERSION 3.25)
project(flatarm_firmware LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

get_filename_component(FLATARM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# Same flags on both sides: no fused multiply-add (bit-identical float), no exceptions, no
# RTTI, no Eigen heap; warnings are errors as in the main project.
add_library(fw_flags INTERFACE)
target_compile_options(fw_flags INTERFACE -ffp-contract=off -Wall -Wextra -Wpedantic -Werror
                                          $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
target_compile_definitions(fw_flags INTERFACE EIGEN_NO_MALLOC)
target_include_directories(fw_flags INTERFACE ${FLATARM_ROOT}/include ${CMAKE_CURRENT_SOURCE_DIR})
# The tracker's matrices are Eigen's (header-only, fixed size, no heap): the host's headers,
# also for the cross build.
find_path(FW_EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 /usr/local/include/eigen3
          PATH_SUFFIXES eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
target_include_directories(fw_flags SYSTEM INTERFACE ${FW_EIGEN_INCLUDE})

# The C API and the computation, identical sources for target and host.
add_library(fw_move STATIC ${FLATARM_ROOT}/src/capi/flatarm_c.cpp ${FLATARM_ROOT}/src/capi/tracker_c.cpp move.c)
target_link_libraries(fw_move PUBLIC fw_flags m)
# The single link's C API at -O2 in Release (after CMake's -O3, so it wins): on the M4F -O3
# saves 6 of 289 instructions a sample but unrolls planning into 1.8 KB more flash (measured by
# tools/firmware-check).
target_compile_options(fw_move PRIVATE $<$<CONFIG:Release>:-O2>)
# Print every one of the 1001 samples instead of a handful (to locate a mismatch).
option(FIRMWARE_PRINT_ALL "Print every sample" OFF)
if(FIRMWARE_PRINT_ALL)
  target_compile_definitions(fw_move PRIVATE MOVE_PRINT_ALL)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  add_executable(firmware_host host/main.c host/rounded_trig.c)
  target_link_libraries(firmware_host PRIVATE fw_move)
  # No builtin rewriting of (float)sin((double)x) back into sinf(x).
  set_source_files_properties(host/rounded_trig.c PROPERTIES COMPILE_OPTIONS -fno-builtin)
  # The C++ part needs libstdc++ only for what it uses (nothing at run time); link as C++.
  set_target_properties(firmware_host PROPERTIES LINKER_LANGUAGE CXX)
  return()
endif()

set(_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

add_executable(firmware main.c startup.c semihosting.c)
target_link_libraries(firmware PRIVATE fw_move)
target_link_options(firmware PRIVATE -T${_ld} -nostartfiles
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/firmware.map)
set_target_properties(firmware PROPERTIES SUFFIX .elf LINK_DEPENDS ${_ld} LINKER_LANGUAGE C)

# The size probe: the generator alone, no printf; tools/firmware-check reads its map.
add_executable(size_probe size_probe.c)
target_link_libraries(size_probe PRIVATE fw_move)
target_link_options(size_probe PRIVATE -T${_ld} -nostartfiles -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/size_probe.map)
set_target_properties(size_probe PROPERTIES SUFFIX .elf LINK_DEPENDS ${_ld} LINKER_LANGUAGE C)

# --- The two-joint elastic chain (chain2.c, chain2_move.cpp; tools/firmware-check-chain) ----
# The chain's core uses Eigen (header-only, fixed size, EIGEN_NO_MALLOC).
find_path(FLATARM_FW_EIGEN_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
add_library(fw_chain2 STATIC chain2_move.cpp)
target_include_directories(fw_chain2 SYSTEM PRIVATE ${FLATARM_FW_EIGEN_DIR})
target_link_libraries(fw_chain2 PUBLIC fw_flags m)
add_executable(chain2 chain2.c startup.c semihosting.c)
target_link_libraries(chain2 PRIVATE fw_chain2)
target_link_options(chain2 PRIVATE -T${_ld} -nostartfiles -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/chain2.map)
set_target_properties(chain2 PROPERTIES SUFFIX .elf LINK_DEPENDS ${_ld} LINKER_LANGUAGE C)
