# Install rules, the CMake package (find_package(undertow), from the build
# tree and from an install) and the pkg-config file. The build-tree package
# is <build>/cmake/build-tree (undertow_DIR).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(UNDERTOW_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/undertow/plugins)
set(UNDERTOW_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/undertow)

set_target_properties(undertow_headers PROPERTIES EXPORT_NAME headers)
set_target_properties(undertow_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
set_target_properties(undertow_netcdf_lock PROPERTIES EXPORT_NAME netcdf_lock)
install(TARGETS undertow undertow_netcdf_lock undertow_headers undertow_plugin_sdk EXPORT undertowTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS undertow_uniform undertow_vortex undertow_currents undertow_waves
        LIBRARY DESTINATION ${UNDERTOW_INSTALL_PLUGIN_DIR})
install(TARGETS undertow-netcdf-probe RUNTIME DESTINATION ${UNDERTOW_INSTALL_PLUGIN_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/undertow DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/include/undertow/sdk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/undertow)
install(EXPORT undertowTargets NAMESPACE undertow:: DESTINATION ${UNDERTOW_INSTALL_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/undertowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/undertowConfig.cmake INSTALL_DESTINATION ${UNDERTOW_INSTALL_CMAKE_DIR}
  PATH_VARS UNDERTOW_INSTALL_PLUGIN_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/undertowConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/undertowConfig.cmake ${PROJECT_BINARY_DIR}/cmake/undertowConfigVersion.cmake
        DESTINATION ${UNDERTOW_INSTALL_CMAKE_DIR})

# The build tree as a package too.
export(EXPORT undertowTargets NAMESPACE undertow:: FILE ${PROJECT_BINARY_DIR}/cmake/build-tree/undertowTargets.cmake)
set(UNDERTOW_INSTALL_PLUGIN_DIR_SAVED ${UNDERTOW_INSTALL_PLUGIN_DIR})
set(UNDERTOW_INSTALL_PLUGIN_DIR ${UNDERTOW_PLUGIN_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/undertowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/build-tree/undertowConfig.cmake INSTALL_DESTINATION ${PROJECT_BINARY_DIR}/cmake/build-tree
  INSTALL_PREFIX ${PROJECT_BINARY_DIR} PATH_VARS UNDERTOW_INSTALL_PLUGIN_DIR)
set(UNDERTOW_INSTALL_PLUGIN_DIR ${UNDERTOW_INSTALL_PLUGIN_DIR_SAVED})

configure_file(${PROJECT_SOURCE_DIR}/cmake/undertow.pc.in ${PROJECT_BINARY_DIR}/undertow.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/undertow.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/build-tree/undertowConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)

# One licence for the whole repository (MIT); every manifest names it.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
