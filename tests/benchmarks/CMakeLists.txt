find_package(benchmark REQUIRED)

add_executable(vortex_bench vortex_bench.cpp)
target_link_libraries(vortex_bench PRIVATE undertow_vortex_model undertow_headers benchmark::benchmark
                      ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(vortex_bench PRIVATE UNDERTOW_PLUGIN_DIR="${UNDERTOW_PLUGIN_DIR}")
add_dependencies(vortex_bench undertow_vortex)

add_executable(grid_bench grid_bench.cpp)
target_link_libraries(grid_bench PRIVATE undertow_currents_internals benchmark::benchmark Threads::Threads)
target_compile_definitions(grid_bench PRIVATE UNDERTOW_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_executable(waves_bench waves_bench.cpp)
target_link_libraries(waves_bench PRIVATE undertow_waves_internals undertow_mesh_bodies undertow benchmark::benchmark
                      Threads::Threads)
target_compile_definitions(waves_bench PRIVATE UNDERTOW_MESHES="${PROJECT_SOURCE_DIR}/meshes")
add_dependencies(waves_bench undertow_waves)

if(TARGET undertow_mujoco_host)
  set(_host ${PROJECT_SOURCE_DIR}/examples/mujoco_host)
  add_executable(fleet_bench fleet_bench.cpp ${_host}/mujoco_host.cpp ${_host}/vehicle.cpp ${_host}/radiation_memory.cpp)
  target_include_directories(fleet_bench PRIVATE ${_host} ${MUJOCO_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(fleet_bench PRIVATE ${MUJOCO_LIBRARY} undertow Eigen3::Eigen benchmark::benchmark Threads::Threads)
  target_compile_definitions(fleet_bench PRIVATE UNDERTOW_REMUS_STL="${PROJECT_SOURCE_DIR}/meshes/remus100.stl"
                             UNDERTOW_PLUGIN_DIR="${UNDERTOW_PLUGIN_DIR}")
  add_dependencies(fleet_bench undertow_vortex undertow_waves)
endif()

# The ROS node's load for a fleet (run_ros_fleet_bench.sh): a publisher of
# odometry and a counter of the answers.
if(TARGET undertow_ros)
  add_executable(ros_fleet_load ros_fleet_load.cpp)
  set_target_properties(ros_fleet_load PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros_fleet_load PRIVATE undertow_ros_frames)
endif()
