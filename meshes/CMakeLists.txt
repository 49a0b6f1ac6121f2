# The mesh generator; its output is committed in this folder, and a test
# checks that a rebuild writes the same bytes.
add_library(undertow_mesh_bodies STATIC generator/bodies.cpp generator/mesh_writer.cpp)
target_include_directories(undertow_mesh_bodies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generator)
add_executable(undertow_mesh_generator generator/main.cpp)
set_target_properties(undertow_mesh_generator PROPERTIES OUTPUT_NAME undertow-mesh-generator)
target_link_libraries(undertow_mesh_generator PRIVATE undertow_mesh_bodies)
