add_subdirectory(uniform)
