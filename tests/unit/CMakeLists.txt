undertow_add_gtest(sdk_config_test config_test.cpp sdf_config_test.cpp)
target_link_libraries(sdk_config_test PRIVATE undertow_plugin_sdk)

undertow_add_gtest(frames_test frames_test.cpp)
target_link_libraries(frames_test PRIVATE undertow_headers Eigen3::Eigen)

undertow_add_gtest(vortex_test vortex_kernel_test.cpp vortex_field_test.cpp vortex_statistics_test.cpp
                   vortex_drifter_test.cpp)
target_link_libraries(vortex_test PRIVATE undertow_vortex_model)

if(UNDERTOW_BUILD_FIGURES)
  undertow_add_gtest(render_test render_test.cpp)
  target_link_libraries(render_test PRIVATE undertow_render)
  add_test(NAME figures_vortex_tool
           COMMAND undertow_figures vortex --quiet --json --out ${CMAKE_BINARY_DIR}/test-figures)
endif()
