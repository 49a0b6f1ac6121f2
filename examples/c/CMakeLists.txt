add_executable(undertow_c_host host.c)
set_target_properties(undertow_c_host PROPERTIES OUTPUT_NAME undertow-c-host C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(undertow_c_host PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(undertow_c_host PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(undertow_c_host PRIVATE -pedantic-errors -Werror)
if(UNDERTOW_SANITIZE)
  set_target_properties(undertow_c_host PROPERTIES LINKER_LANGUAGE CXX)
endif()
if(UNDERTOW_BUILD_TESTS)
  add_test(NAME example_c_host_vortex
           COMMAND undertow_c_host ${UNDERTOW_PLUGIN_DIR}/libundertow_vortex.so
                   ${PROJECT_SOURCE_DIR}/examples/configs/vortex.json)
  add_test(NAME example_c_host_uniform
           COMMAND undertow_c_host ${UNDERTOW_PLUGIN_DIR}/libundertow_uniform.so
                   ${PROJECT_SOURCE_DIR}/examples/configs/uniform.json)
  # A wave plugin: no currents (reported, not a failure), one wave wrench.
  add_test(NAME example_c_host_waves
           COMMAND undertow_c_host ${UNDERTOW_PLUGIN_DIR}/libundertow_waves.so
                   ${PROJECT_SOURCE_DIR}/examples/configs/waves_remus_regular.json)
  set_tests_properties(example_c_host_waves PROPERTIES PASS_REGULAR_EXPRESSION "wave wrench \\(body FLU\\)")
endif()
