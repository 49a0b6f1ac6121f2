if(UNDERTOW_BUILD_FIGURES)
  add_executable(undertow_figures main.cpp vortex_figures.cpp currents_figures.cpp bem_figures.cpp
                 second_order_figures.cpp)
  set_target_properties(undertow_figures PROPERTIES OUTPUT_NAME undertow-figures)
  target_link_libraries(undertow_figures PRIVATE undertow_render undertow_output undertow_vortex_model undertow_currents_model
                        undertow_analysis undertow_host undertow_waves_model)
endif()
