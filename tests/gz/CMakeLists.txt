# undertow-gz against real Gazebo transport (ignition-transport 11 on loopback).
undertow_add_gtest(gz_publisher_test gz_publisher_test.cpp)
target_link_libraries(gz_publisher_test PRIVATE undertow PkgConfig::IGN_TRANSPORT)
target_compile_definitions(gz_publisher_test PRIVATE UNDERTOW_GZ_EXE="$<TARGET_FILE:undertow_gz>")
add_dependencies(gz_publisher_test undertow_gz)
