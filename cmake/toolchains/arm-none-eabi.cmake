# Debian's arm-none-eabi GCC for a Cortex-M4F (hard float, single-precision FPU), bare metal.
# Used by examples/firmware (tools/firmware-check); any Cortex-M4F firmware project can use it:
#   cmake -S <project> -B <build> -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "nm")

# No OS to run a test executable on while configuring: try_compile builds a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The core's real-time contract (no exceptions, no RTTI, no heap) and bit-identical float
# results to a host build (-ffp-contract=off: no fused multiply-add on either side).
set(_flatarm_cpu "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${_flatarm_cpu} -ffp-contract=off -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${_flatarm_cpu} -ffp-contract=off -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC")
set(CMAKE_ASM_FLAGS_INIT "${_flatarm_cpu}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_flatarm_cpu} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
