# undertow-gz, a Gazebo transport publisher, built when Debian's
# ignition-transport 11 and ignition-msgs 8 (the Fortress generation) are
# installed; plain builds only, as for the ROS node.
if(UNDERTOW_SANITIZE OR UNDERTOW_FUZZ)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(IGN_TRANSPORT IMPORTED_TARGET GLOBAL ignition-transport11 ignition-msgs8)
if(NOT IGN_TRANSPORT_FOUND)
  message(STATUS "undertow-gz: ignition-transport11 / ignition-msgs8 not found; not built")
  return()
endif()
add_executable(undertow_gz main.cpp)
# C++17, the standard ignition-transport 11's headers were written for.
set_target_properties(undertow_gz PROPERTIES OUTPUT_NAME undertow-gz CXX_STANDARD 17)
target_link_libraries(undertow_gz PRIVATE undertow undertow_model_file
                      PkgConfig::IGN_TRANSPORT)
add_dependencies(undertow_gz undertow_uniform undertow_vortex undertow_currents)
install(TARGETS undertow_gz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
