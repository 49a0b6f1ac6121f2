<?xml version="1.0"?>
<package format="2">
  <name>undertow_ros_tests</name>
  <version>0.1.0</version>
  <description>rostests of undertow-ros against the C ABI.</description>
  <maintainer email="undertow@example.org">Undertow</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>undertow_ros</test_depend>
</package>
