# undertow-ros against real ROS 1: the frame conversions as a unit test, and
# the node in a rostest against a private roscore (run_rostest.sh), its
# values checked bit for bit against the C ABI through the Python package.
undertow_add_gtest(ros_world_frame_test world_frame_test.cpp)
set_target_properties(ros_world_frame_test PROPERTIES CXX_STANDARD 17)
target_link_libraries(ros_world_frame_test PRIVATE undertow_ros_frames)
foreach(case currents waves sim_time)
  set(extra "")
  if(case STREQUAL waves)
    set(extra waves_model:=${PROJECT_SOURCE_DIR}/examples/configs/waves_remus_regular_model.json)
  elseif(case STREQUAL sim_time)
    set(extra sim_time:=true)
  endif()
  add_test(NAME ros_node_publishes_the_abi_values_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_rostest.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/currents_follow_vehicles.test
                   model:=${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json ${extra})
  set_tests_properties(ros_node_publishes_the_abi_values_${case} PROPERTIES TIMEOUT 180)
endforeach()
