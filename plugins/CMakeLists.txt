add_subdirectory(uniform)
add_subdirectory(vortex)
add_subdirectory(currents)
add_subdirectory(waves)
