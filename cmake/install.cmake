# Installs the header-only core as flatarm::flatarm with a config and version file.
include(CMakePackageConfigHelpers)

install(DIRECTORY include/flatarm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(TARGETS flatarm EXPORT flatarmTargets)
install(EXPORT flatarmTargets NAMESPACE flatarm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flatarm)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/flatarmConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flatarm)
# Header-only: the version file must not pin the consumer's pointer size.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flatarmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/flatarmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flatarm)
