add_subdirectory(cli)
add_subdirectory(figures)
add_subdirectory(c)
add_subdirectory(rust)
