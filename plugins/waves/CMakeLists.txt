find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)

# Wave physics, vehicle meshes and strip theory, free of the ABI: the plugin,
# mesh2forces and the tests build on it.
add_library(undertow_waves_model STATIC
  linear_wave.cpp triangle_mesh.cpp mesh_loader.cpp mesh_check.cpp
  embree_solid.cpp section_slicer.cpp section_added_mass.cpp strip_model.cpp fin_placement.cpp
  vehicle_body.cpp sea_state.cpp calibration.cpp wave_load_table.cpp)
target_include_directories(undertow_waves_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(undertow_waves_model PUBLIC Eigen3::Eigen undertow_plugin_sdk
                      PRIVATE assimp::assimp embree)
target_sources(undertow_waves_model PRIVATE builtin_meshes.cpp validity.cpp waves_config.cpp
               exponential_integral.cpp section_free_surface.cpp)
target_link_libraries(undertow_waves_model PRIVATE undertow_mesh_bodies)

undertow_add_plugin(waves plugin.cpp)
target_link_libraries(undertow_waves PRIVATE undertow_waves_model)
