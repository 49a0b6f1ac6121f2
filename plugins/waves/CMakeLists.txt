# Wave physics, free of the ABI. The wave plugin itself (strip theory on the
# mesh's sections) builds on this; see docs/waves.md for what exists so far.
add_library(undertow_waves_model STATIC linear_wave.cpp)
target_include_directories(undertow_waves_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
