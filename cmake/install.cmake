# Install rules per component: headers, libraries, the CMake package `flatarm` (targets
# flatarm::flatarm, and the components flatarm::sim and flatarm::c when they are built) and the
# pkg-config file of the C library. Each component goes into its own export set, so the package
# config loads only what was installed and asked for (cmake/flatarmConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(_flatarm_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/flatarm)

# Core: every header under include/flatarm but those of the compiled components.
install(DIRECTORY include/flatarm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT flatarm
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h"
        PATTERN "sim" EXCLUDE
        PATTERN "c" EXCLUDE)
install(TARGETS flatarm EXPORT flatarmTargets)
install(EXPORT flatarmTargets NAMESPACE flatarm:: DESTINATION ${_flatarm_cmake_dir} COMPONENT flatarm)

set(_flatarm_components "")
if(FLATARM_BUILD_SIM)
  install(DIRECTORY include/flatarm/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flatarm COMPONENT sim
          FILES_MATCHING PATTERN "*.hpp")
  install(TARGETS flatarm_sim EXPORT flatarm-simTargets ARCHIVE COMPONENT sim)
  install(EXPORT flatarm-simTargets NAMESPACE flatarm:: DESTINATION ${_flatarm_cmake_dir} COMPONENT sim)
  list(APPEND _flatarm_components sim)
endif()
if(FLATARM_BUILD_CAPI)
  install(DIRECTORY include/flatarm/c DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flatarm COMPONENT c
          FILES_MATCHING PATTERN "*.h")
  install(TARGETS flatarm_c EXPORT flatarm-cTargets ARCHIVE COMPONENT c)
  install(EXPORT flatarm-cTargets NAMESPACE flatarm:: DESTINATION ${_flatarm_cmake_dir} COMPONENT c)
  list(APPEND _flatarm_components c)

  # pkg-config for C and plain-Makefile builds. Relocatable: the prefix is found from the .pc's
  # own place, so `cmake --install --prefix DIR` anywhere works. The library is C++ built without
  # exceptions and RTTI; a Release build calls nothing in libstdc++, but one with
  # _GLIBCXX_ASSERTIONS (the sanitize preset) does, so a C link names it, and libm for sin, cos.
  set(_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  file(RELATIVE_PATH FLATARM_PC_PREFIX_FROM_PCFILEDIR /_/${_pc_dir} /_)
  string(REGEX REPLACE "/$" "" FLATARM_PC_PREFIX_FROM_PCFILEDIR "${FLATARM_PC_PREFIX_FROM_PCFILEDIR}")
  configure_file(${CMAKE_CURRENT_LIST_DIR}/flatarm-c.pc.in ${CMAKE_CURRENT_BINARY_DIR}/flatarm-c.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flatarm-c.pc DESTINATION ${_pc_dir} COMPONENT c)
endif()
if(FLATARM_BUILD_CLI)
  install(TARGETS flatarm_cli RUNTIME COMPONENT cli)
endif()

set(FLATARM_INSTALLED_COMPONENTS "${_flatarm_components}")
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/flatarmConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfig.cmake
                              INSTALL_DESTINATION ${_flatarm_cmake_dir})
# The core is header-only, so the version file must not pin the consumer's pointer size; the
# static libraries of the components are only for the architecture they were built on anyway.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flatarmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfigVersion.cmake
        DESTINATION ${_flatarm_cmake_dir} COMPONENT flatarm)
