add_library(undertow_model_file STATIC model_file.cpp model_time.cpp)
target_include_directories(undertow_model_file PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(undertow_model_file PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE undertow_plugin_sdk undertow_currents_model)
