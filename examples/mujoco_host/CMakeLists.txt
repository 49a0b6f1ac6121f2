# A real host: MuJoCo 2.2 (Debian's libmujoco-dev) driving a REMUS 100
# through Undertow's loader. Built when MuJoCo and the figures are there.
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which no package
# it depends on installs; the library and header are found directly instead.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR AND UNDERTOW_BUILD_FIGURES)
  add_executable(undertow_mujoco_host main.cpp mujoco_host.cpp vehicle.cpp radiation_memory.cpp)
  set_target_properties(undertow_mujoco_host PROPERTIES OUTPUT_NAME undertow-mujoco-host)
  target_link_libraries(undertow_mujoco_host PRIVATE ${MUJOCO_LIBRARY} undertow undertow_render undertow_host Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
  target_include_directories(undertow_mujoco_host PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include ${MUJOCO_INCLUDE_DIR})
  add_dependencies(undertow_mujoco_host undertow_vortex undertow_waves)
  if(UNDERTOW_BUILD_TESTS)
    add_test(NAME mujoco_host_seed_trajectories
             COMMAND undertow_mujoco_host --mesh ${PROJECT_SOURCE_DIR}/meshes/remus100.stl
                     --out ${CMAKE_BINARY_DIR}/test-figures/mujoco --minutes 5 --json --quiet)
    add_test(NAME mujoco_host_help COMMAND undertow_mujoco_host --help)
    # Issue 18 item 21: these crashed (SIGSEGV, SIGFPE); now usage errors, status 2.
    add_test(NAME mujoco_host_refuses_run_lengths_out_of_range
             COMMAND sh -c "for m in 1e6 0.0001 x; do $<TARGET_FILE:undertow_mujoco_host> --mesh ${PROJECT_SOURCE_DIR}/meshes/remus100.stl --minutes $m --quiet >/dev/null 2>&1; s=$?; [ $s -eq 2 ] || { echo \"--minutes $m gave exit $s\"; exit 1; }; done")
  endif()
else()
  message(STATUS "MuJoCo not found: examples/mujoco_host is not built")
endif()
