# A user's project: finds the installed (or build-tree) Undertow with
# find_package and calls a plugin through the loader.
cmake_minimum_required(VERSION 3.16)
project(undertow_external_user LANGUAGES C)
find_package(undertow 0.1 REQUIRED)
add_executable(external_user main.c)
target_link_libraries(external_user PRIVATE undertow::undertow)
target_compile_definitions(external_user PRIVATE UNDERTOW_PLUGIN_DIR_FROM_PACKAGE="${undertow_PLUGIN_DIR}")
