# Helpers for hosts: what a simulator does with the currents it is given.
add_library(undertow_host INTERFACE)
target_include_directories(undertow_host INTERFACE ${PROJECT_SOURCE_DIR}/tools)
