# `find_package(wetparticles)` from another project: headers, the static library and its deps.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS wetparticles EXPORT wetparticlesTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION include/wetparticles)
install(DIRECTORY reference/ DESTINATION include/wetparticles FILES_MATCHING PATTERN "*.hpp")
install(EXPORT wetparticlesTargets NAMESPACE wetparticles:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetparticles)
configure_package_config_file(cmake/wetparticlesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wetparticlesConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetparticles)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wetparticlesConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wetparticlesConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wetparticlesConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetparticles)
