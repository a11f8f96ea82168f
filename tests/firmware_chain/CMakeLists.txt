# The two-joint elastic chain on the Cortex-M4F (tools/firmware-check-chain): cross build,
# QEMU run with instruction counts, samples against the host's float plan, no allocator.
# The script's exit status decides (0 pass, 1 fail, 77 skipped). Skipped without arm-none-eabi-gcc and qemu-system-arm, or without the CLI to compare with.
find_program(FLATARM_ARM_GCC arm-none-eabi-gcc)
find_program(FLATARM_QEMU_ARM qemu-system-arm)
if(FLATARM_ARM_GCC AND FLATARM_QEMU_ARM AND TARGET flatarm_cli)
  add_test(NAME firmware.chain
           COMMAND ${PROJECT_SOURCE_DIR}/tools/firmware-check-chain --build-dir ${CMAKE_CURRENT_BINARY_DIR}/check
                   --flatarm $<TARGET_FILE:flatarm_cli>)
else()
  add_test(NAME firmware.chain
           COMMAND sh -c "echo 'firmware.chain skipped: arm-none-eabi-gcc, qemu-system-arm or the CLI missing'; exit 77")
endif()
set_tests_properties(firmware.chain PROPERTIES LABELS "firmware;chain" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
