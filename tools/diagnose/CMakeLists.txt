# undertow diagnose: measured data against a model through the ABI, causes,
# the extended configuration, the gain (docs/diagnose.md).
# records/ reads measurements, currents/ and waves/ hold each diagnosis,
# common/ what both share.
add_library(undertow_diagnose STATIC
  records/csv_table.cpp records/current_record.cpp records/dolfyn_profile.cpp
  records/wave_record.cpp records/database_record.cpp records/heldout_join.cpp
  currents/constituent_table.cpp currents/current_effects.cpp currents/current_residual.cpp currents/current_report.cpp
  currents/diagnose_currents.cpp currents/mean_profile.cpp
  waves/wave_model.cpp waves/wave_effects.cpp waves/wave_error.cpp waves/wave_report.cpp
  waves/diagnose_waves.cpp waves/wave_synthesis.cpp
  common/report_markdown.cpp common/cause_selection.cpp common/significance.cpp
  common/diagnosis.cpp common/diagnosis_driver.cpp)
target_include_directories(undertow_diagnose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(undertow_diagnose PUBLIC nlohmann_json::nlohmann_json undertow undertow_plugin_sdk undertow_output
                      PRIVATE undertow_currents_model undertow_waves_model undertow_analysis
                              undertow_netcdf_file PkgConfig::NETCDF)
if(UNDERTOW_BUILD_FIGURES)
  target_link_libraries(undertow_diagnose PRIVATE undertow_render)
  target_compile_definitions(undertow_diagnose PRIVATE UNDERTOW_DIAGNOSE_FIGURES)
endif()
