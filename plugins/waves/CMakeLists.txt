find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)

# Wave physics, vehicle meshes and strip theory, free of the ABI, in
# layers: mesh/ (loading, checking, the Embree solid, slicing), strip/ (the
# section problems and the strip sums), sea/ (waves, sea states, the
# time-domain tables, calibration), and database/ (a BEM code's tables as
# the same kind of model). The plugin, mesh2forces and the tests build on it.
add_library(undertow_waves_model STATIC
  mesh/triangle_mesh.cpp mesh/mesh_loader.cpp mesh/mesh_check.cpp mesh/embree_solid.cpp
  mesh/section_slicer.cpp mesh/builtin_meshes.cpp mesh/mesh_assembly.cpp
  panel/source_triangle.cpp panel/patch_tree.cpp panel/panel_patches.cpp panel/patch_influence.cpp panel/potential_flow_3d.cpp
  panel/cache_files.cpp panel/flow_cache.cpp panel/panel_refinement.cpp panel/wave_green_function.cpp panel/finite_depth_green_function.cpp panel/low_rank_matrix.cpp panel/free_surface_patches.cpp panel/free_surface_cache.cpp panel/free_surface_flow.cpp panel/mean_wave_load.cpp panel/surface_gradient.cpp
  strip/section_added_mass.cpp strip/section_free_surface.cpp strip/section_mean_load.cpp strip/exponential_integral.cpp
  strip/strip_model.cpp strip/far_field_damping.cpp strip/fin_placement.cpp strip/vehicle_body.cpp strip/validity.cpp
  database/hydro_database.cpp database/capytaine_reader.cpp database/wamit_reader.cpp
  database/monotone_cubic.cpp database/cubic_spline.cpp
  database/database_model.cpp
  sea/linear_wave.cpp sea/sea_state.cpp sea/calibration.cpp sea/wave_load_table.cpp sea/slow_drift_table.cpp sea/radiation_kernel.cpp
  waves_config.cpp)
undertow_model_interface(waves)
target_link_libraries(undertow_waves_model PUBLIC Eigen3::Eigen undertow_plugin_sdk Threads::Threads
                      PRIVATE assimp::assimp embree undertow_mesh_bodies undertow_netcdf_file undertow_netcdf_probe
                              PkgConfig::NETCDF)

undertow_add_plugin(waves plugin.cpp)
target_link_libraries(undertow_waves PRIVATE undertow_waves_model)
