find_package(assimp REQUIRED)

# Wave physics and vehicle meshes, free of the ABI. The wave plugin itself
# (strip theory on the mesh's sections) builds on this; see docs/waves.md.
add_library(undertow_waves_model STATIC linear_wave.cpp triangle_mesh.cpp mesh_loader.cpp mesh_check.cpp)
target_include_directories(undertow_waves_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(undertow_waves_model PUBLIC Eigen3::Eigen undertow_plugin_sdk PRIVATE assimp::assimp)
