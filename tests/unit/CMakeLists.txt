undertow_add_gtest(sdk_config_test config_test.cpp sdf_config_test.cpp)
target_link_libraries(sdk_config_test PRIVATE undertow_plugin_sdk)

undertow_add_gtest(frames_test frames_test.cpp)
target_link_libraries(frames_test PRIVATE undertow_headers Eigen3::Eigen)

undertow_add_gtest(vortex_test vortex_kernel_test.cpp sin_cos_kernel_test.cpp vortex_field_test.cpp
                   vortex_statistics_test.cpp
                   vortex_drifter_test.cpp)
target_link_libraries(vortex_test PRIVATE undertow_vortex_internals undertow_host)

if(UNDERTOW_BUILD_FIGURES)
  undertow_add_gtest(render_test render_test.cpp)
  target_link_libraries(render_test PRIVATE undertow_render)
  add_test(NAME figures_vortex_tool
           COMMAND undertow_figures vortex --quiet --json --force --out ${CMAKE_BINARY_DIR}/test-figures)
  add_test(NAME figures_bem_tool
           COMMAND undertow_figures bem --quiet --json --force --bem-dir ${PROJECT_SOURCE_DIR}/../shared/bem
                   --out ${CMAKE_BINARY_DIR}/test-figures)
  add_test(NAME figures_currents_tool
           COMMAND undertow_figures currents --quiet --json --force --data-dir ${PROJECT_SOURCE_DIR}/../shared/data
                   --out ${CMAKE_BINARY_DIR}/test-figures)
endif()

undertow_add_gtest(currents_test currents_time_test.cpp currents_grid_test.cpp currents_tide_test.cpp
                   currents_compose_test.cpp harmonic_analysis_test.cpp)
target_link_libraries(currents_test PRIVATE undertow_currents_internals undertow_analysis PkgConfig::NETCDF Eigen3::Eigen)
target_compile_definitions(currents_test PRIVATE UNDERTOW_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                                UNDERTOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

undertow_add_gtest(meshes_test meshes_test.cpp)
target_link_libraries(meshes_test PRIVATE undertow_mesh_bodies)

undertow_add_gtest(waves_test linear_wave_test.cpp)
target_link_libraries(waves_test PRIVATE undertow_waves_model)

undertow_add_gtest(mesh_check_test mesh_check_test.cpp mesh_assembly_test.cpp)
target_link_libraries(mesh_check_test PRIVATE undertow_waves_model)
target_compile_definitions(mesh_check_test PRIVATE UNDERTOW_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")

undertow_add_gtest(strip_theory_test strip_theory_test.cpp)
target_link_libraries(strip_theory_test PRIVATE undertow_waves_internals undertow_mesh_bodies)
target_compile_definitions(strip_theory_test PRIVATE UNDERTOW_MESHES="${PROJECT_SOURCE_DIR}/meshes"
                           UNDERTOW_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")

undertow_add_gtest(potential_flow_3d_test potential_flow_3d_test.cpp)
target_link_libraries(potential_flow_3d_test PRIVATE undertow_waves_model undertow_mesh_bodies)

undertow_add_gtest(free_surface_flow_test free_surface_flow_test.cpp)
target_link_libraries(free_surface_flow_test PRIVATE undertow_waves_internals undertow_mesh_bodies)
undertow_add_gtest(finite_depth_flow_test finite_depth_flow_test.cpp)
target_link_libraries(finite_depth_flow_test PRIVATE undertow_waves_internals undertow_mesh_bodies)

undertow_add_gtest(bem_reference_test bem_reference_test.cpp)
target_link_libraries(bem_reference_test PRIVATE undertow_waves_internals nlohmann_json::nlohmann_json)
target_compile_definitions(bem_reference_test PRIVATE UNDERTOW_SHARED_BEM="${PROJECT_SOURCE_DIR}/../shared/bem")

undertow_add_gtest(hydro_database_test hydro_database_test.cpp)
target_link_libraries(hydro_database_test PRIVATE undertow_waves_internals nlohmann_json::nlohmann_json)
target_compile_definitions(hydro_database_test PRIVATE UNDERTOW_SHARED_BEM="${PROJECT_SOURCE_DIR}/../shared/bem")

undertow_add_gtest(netcdf_probe_test netcdf_probe_test.cpp)
target_link_libraries(netcdf_probe_test PRIVATE undertow_netcdf_probe undertow_netcdf_lock PkgConfig::NETCDF)
target_compile_definitions(netcdf_probe_test PRIVATE UNDERTOW_SHARED_BEM="${PROJECT_SOURCE_DIR}/../shared/bem")

undertow_add_gtest(mean_wave_load_test mean_wave_load_test.cpp)
target_link_libraries(mean_wave_load_test PRIVATE undertow_waves_internals undertow_mesh_bodies)

undertow_add_gtest(slow_drift_table_test slow_drift_table_test.cpp)
target_link_libraries(slow_drift_table_test PRIVATE undertow_waves_internals)

undertow_add_gtest(finite_depth_green_function_test finite_depth_green_function_test.cpp)
target_link_libraries(finite_depth_green_function_test PRIVATE undertow_waves_internals)
undertow_add_gtest(low_rank_influence_test low_rank_influence_test.cpp)
target_link_libraries(low_rank_influence_test PRIVATE undertow_waves_internals undertow_mesh_bodies)
undertow_add_gtest(patch_tree_test patch_tree_test.cpp)
target_link_libraries(patch_tree_test PRIVATE undertow_waves_internals undertow_mesh_bodies)

undertow_add_gtest(bracketed_minimum_test bracketed_minimum_test.cpp)
target_link_libraries(bracketed_minimum_test PRIVATE undertow_diagnose)

undertow_add_gtest(heldout_join_test heldout_join_test.cpp)
target_link_libraries(heldout_join_test PRIVATE undertow_diagnose)

undertow_add_gtest(diagnosis_driver_test diagnosis_driver_test.cpp)
target_link_libraries(diagnosis_driver_test PRIVATE undertow_diagnose)
