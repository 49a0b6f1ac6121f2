# undertow-ros, a ROS 1 node (roscpp), built when Debian's ROS 1 is installed
# (scripts/setup.sh installs it). Not a catkin package: pkg-config finds
# roscpp and tf2, and the build writes a package folder (package.xml, launch
# files, the node) that ROS_PACKAGE_PATH points roslaunch and rostest at.
# Plain builds only: ROS's libraries are not instrumented, and the node's own
# code is tested through its rostest.
if(UNDERTOW_SANITIZE OR UNDERTOW_FUZZ)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROS1 IMPORTED_TARGET roscpp rostime roscpp_serialization tf2_ros tf2
                  tf2_geometry_msgs)
if(NOT ROS1_FOUND)
  message(STATUS "undertow-ros: ROS 1 (libroscpp-dev, libtf2-ros-dev) not found; not built")
  return()
endif()
# C++17: ROS 1's generated message headers use std::allocator<void>::rebind,
# which C++20 removed.
add_library(undertow_ros_frames STATIC world_frame.cpp)
set_target_properties(undertow_ros_frames PROPERTIES CXX_STANDARD 17)
target_include_directories(undertow_ros_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(undertow_ros_frames PUBLIC undertow PkgConfig::ROS1)
add_executable(undertow_ros main.cpp vehicle_bridge.cpp)
set_target_properties(undertow_ros PROPERTIES OUTPUT_NAME undertow-ros CXX_STANDARD 17)
target_link_libraries(undertow_ros PRIVATE undertow_ros_frames undertow_model_file)
add_dependencies(undertow_ros undertow_uniform undertow_vortex undertow_currents undertow_waves)

set(UNDERTOW_ROS_PACKAGE ${CMAKE_BINARY_DIR}/ros/undertow_ros CACHE INTERNAL "")
configure_file(package.xml ${UNDERTOW_ROS_PACKAGE}/package.xml COPYONLY)
file(GLOB launch_files ${CMAKE_CURRENT_SOURCE_DIR}/launch/*.launch)
foreach(f ${launch_files})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${UNDERTOW_ROS_PACKAGE}/launch/${n} @ONLY)
endforeach()
add_custom_command(TARGET undertow_ros POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:undertow_ros>
          ${UNDERTOW_ROS_PACKAGE}/undertow-ros)
install(TARGETS undertow_ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
