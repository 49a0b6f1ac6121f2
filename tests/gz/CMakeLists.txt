# undertow-gz against real Gazebo transport (ignition-transport 11 on loopback).
undertow_add_gtest(gz_publisher_test gz_publisher_test.cpp)
target_link_libraries(gz_publisher_test PRIVATE undertow PkgConfig::IGN_TRANSPORT)
target_compile_definitions(gz_publisher_test PRIVATE UNDERTOW_GZ_EXE="$<TARGET_FILE:undertow_gz>")
add_dependencies(gz_publisher_test undertow_gz)

# mesh2forces --export read back with libsdformat 12, Gazebo Sim's own parser.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDFORMAT IMPORTED_TARGET sdformat12)
if(SDFORMAT_FOUND)
  undertow_add_gtest(sdf_export_test sdf_export_test.cpp)
  target_link_libraries(sdf_export_test PRIVATE PkgConfig::SDFORMAT nlohmann_json::nlohmann_json)
  target_compile_definitions(sdf_export_test PRIVATE
                             UNDERTOW_MESH2FORCES_EXE="$<TARGET_FILE:mesh2forces>")
  add_dependencies(sdf_export_test mesh2forces)
endif()
