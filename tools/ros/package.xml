<?xml version="1.0"?>
<package format="2">
  <name>undertow_ros</name>
  <version>0.1.0</version>
  <description>Undertow's ocean currents and wave loads for ROS 1 worlds (UUV Simulator, DAVE).</description>
  <maintainer email="undertow@example.org">Undertow</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_ros</depend>
</package>
