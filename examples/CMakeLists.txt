add_subdirectory(mujoco_host)
add_subdirectory(c)
add_subdirectory(rust)
