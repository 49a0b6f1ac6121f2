# What every tool's written files share: refuse to replace without --force,
# write under temporary names, rename into place when all are complete.
add_library(undertow_output STATIC output_files.cpp)
target_include_directories(undertow_output PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(undertow_output PUBLIC undertow_plugin_sdk)
