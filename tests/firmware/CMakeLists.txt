# The Cortex-M4F firmware check (tools/firmware-check): cross build, QEMU run with instruction
# counts, bit-exact comparison with the host, no allocator. Needs Debian's arm-none-eabi
# toolchain and qemu-system-arm (tools/install-deps installs them); skipped without them.
find_program(FLATARM_ARM_GCC arm-none-eabi-gcc)
find_program(FLATARM_QEMU_ARM qemu-system-arm)
if(FLATARM_ARM_GCC AND FLATARM_QEMU_ARM)
  add_test(NAME firmware.check
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_last_line.sh ${PROJECT_SOURCE_DIR}/tools/firmware-check
                   --build-dir ${CMAKE_CURRENT_BINARY_DIR}/check)
else()
  add_test(NAME firmware.check
           COMMAND sh -c "echo 'firmware.check skipped: arm-none-eabi-gcc or qemu-system-arm not found (tools/install-deps)'; exit 77")
endif()
# Builds two small CMake projects and runs QEMU for about 3 s; RUN_SERIAL keeps its -j2
# builds from competing with the rest of the suite.
set_tests_properties(firmware.check PROPERTIES LABELS firmware SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
