# The public C headers, for everything that talks to the boundary.
add_library(undertow_headers INTERFACE)
target_include_directories(undertow_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)

# The plugin author's helper: linked statically into every plugin, so each
# plugin library is self-contained and exports only the env_* names.
add_library(undertow_plugin_sdk STATIC
  src/boundary.cpp
  src/config.cpp
  src/sdf_config.cpp
  src/logger.cpp
  src/limits.cpp
  src/regular_file.cpp
  src/netcdf_header_check.cpp)
target_include_directories(undertow_plugin_sdk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
target_link_libraries(undertow_plugin_sdk PUBLIC undertow_headers nlohmann_json::nlohmann_json
                      PRIVATE tinyxml2::tinyxml2)

# NetCDF files read with the C library's own API (a BEM database, an
# ADCP's profiles): only what needs it links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
add_library(undertow_netcdf_lock SHARED src/netcdf_lock.cpp)
target_include_directories(undertow_netcdf_lock PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
add_library(undertow_netcdf_file STATIC src/netcdf_file.cpp)
target_link_libraries(undertow_netcdf_file PUBLIC undertow_plugin_sdk undertow_netcdf_lock undertow_netcdf_probe
                      PkgConfig::NETCDF)

# The helper that reads a NetCDF-4 file in a process of its own and writes its
# classic copy, so that HDF5 never runs in a host (netcdf_probe.hpp). It sits
# beside the plugins, where they look for it.
add_executable(undertow-netcdf-probe src/netcdf_probe_main.cpp)
target_link_libraries(undertow-netcdf-probe PRIVATE PkgConfig::NETCDF)
set_target_properties(undertow-netcdf-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${UNDERTOW_PLUGIN_DIR})
add_library(undertow_netcdf_probe STATIC src/netcdf_probe.cpp)
target_link_libraries(undertow_netcdf_probe PUBLIC undertow_plugin_sdk PRIVATE ${CMAKE_DL_LIBS})
include(GNUInstallDirs)
target_compile_definitions(undertow_netcdf_probe PRIVATE
  UNDERTOW_NETCDF_PROBE_BUILD_PATH="${UNDERTOW_PLUGIN_DIR}/undertow-netcdf-probe"
  UNDERTOW_NETCDF_PROBE_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBDIR}/undertow/plugins/undertow-netcdf-probe")
add_dependencies(undertow_netcdf_probe undertow-netcdf-probe)

# Builds one plugin library libundertow_<name>.so into the plugin folder.
function(undertow_add_plugin name)
  set(target undertow_${name})
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE undertow_plugin_sdk)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UNDERTOW_PLUGIN_DIR}
                        INSTALL_RPATH "$ORIGIN/../..;${CMAKE_INSTALL_FULL_LIBDIR}")
  # Never unmapped once loaded (-z nodelete): the NetCDF/HDF5 libraries a
  # plugin pulls in register thread-exit destructors (pthread keys) that a
  # host's worker thread runs when it ends, after the plugin was closed.
  target_link_options(${target} PRIVATE -Wl,-z,nodelete
    -Wl,--version-script=${PROJECT_SOURCE_DIR}/abi/plugin.map ${UNDERTOW_NO_UNDEFINED})
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/abi/plugin.map)
endfunction()

