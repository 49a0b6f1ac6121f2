# undertow diagnose: measured data against a model through the ABI, causes,
# the extended configuration, the gain (docs/diagnose.md).
add_library(undertow_diagnose STATIC csv_table.cpp current_record.cpp current_effects.cpp
            diagnose_currents.cpp wave_record.cpp wave_model.cpp wave_effects.cpp diagnose_waves.cpp
            wave_synthesis.cpp report_markdown.cpp)
target_include_directories(undertow_diagnose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(undertow_diagnose PUBLIC nlohmann_json::nlohmann_json undertow undertow_plugin_sdk
                      PRIVATE undertow_currents_model undertow_waves_model)
if(UNDERTOW_BUILD_FIGURES)
  target_link_libraries(undertow_diagnose PRIVATE undertow_render)
  target_compile_definitions(undertow_diagnose PRIVATE UNDERTOW_DIAGNOSE_FIGURES)
endif()
