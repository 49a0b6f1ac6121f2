# The field itself, free of JSON and ABI, for tests, tools and the plugin.
add_library(undertow_vortex_model STATIC
  vortex_kernel.cpp vortex_kernel_avx512.cpp vortex_field.cpp forecast_noise.cpp vortex_config.cpp)
undertow_model_interface(vortex)
target_link_libraries(undertow_vortex_model PUBLIC undertow_plugin_sdk)
# Bit-identical clones: no fused multiply-add contraction, same operation order.
set_source_files_properties(vortex_kernel.cpp vortex_kernel_avx512.cpp forecast_noise.cpp PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off;-fopenmp-simd")
target_compile_options(undertow_vortex_model PRIVATE -ffp-contract=off)

undertow_add_plugin(vortex plugin.cpp)
target_link_libraries(undertow_vortex PRIVATE undertow_vortex_model)
