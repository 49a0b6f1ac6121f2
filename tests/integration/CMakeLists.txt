undertow_add_gtest(loader_test loader_test.cpp)
target_link_libraries(loader_test PRIVATE undertow)
add_dependencies(loader_test undertow_uniform version_out_of_range throws_everywhere missing_symbol
                 old_interface)

undertow_add_gtest(uniform_plugin_test uniform_plugin_test.cpp)
target_link_libraries(uniform_plugin_test PRIVATE undertow)
add_dependencies(uniform_plugin_test undertow_uniform)

undertow_add_gtest(concurrency_test concurrency_test.cpp)
target_link_libraries(concurrency_test PRIVATE undertow)
add_dependencies(concurrency_test undertow_uniform undertow_vortex undertow_currents undertow_waves)
# What the ThreadSanitizer stage builds: the programs holding Concurrency tests.
add_custom_target(undertow_concurrency_tests)

undertow_add_gtest(vortex_plugin_test vortex_plugin_test.cpp)
target_link_libraries(vortex_plugin_test PRIVATE undertow)
add_dependencies(vortex_plugin_test undertow_vortex)

undertow_add_gtest(currents_plugin_test currents_plugin_test.cpp)
target_link_libraries(currents_plugin_test PRIVATE undertow)
add_dependencies(currents_plugin_test undertow_currents)

undertow_add_gtest(waves_plugin_test waves_plugin_test.cpp)
target_link_libraries(waves_plugin_test PRIVATE undertow)
add_dependencies(waves_plugin_test undertow_waves)

undertow_add_gtest(diagnose_test diagnose_test.cpp)
target_link_libraries(diagnose_test PRIVATE undertow_diagnose undertow PkgConfig::NETCDF)
target_compile_definitions(diagnose_test PRIVATE UNDERTOW_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
add_dependencies(diagnose_test undertow_vortex undertow_currents)

undertow_add_gtest(diagnose_waves_test diagnose_waves_test.cpp)
target_link_libraries(diagnose_waves_test PRIVATE undertow_diagnose undertow)
add_dependencies(diagnose_waves_test undertow_waves)
add_dependencies(undertow_concurrency_tests concurrency_test diagnose_waves_test abi_threaded_host)

undertow_add_gtest(hardening_test hardening_test.cpp)
target_link_libraries(hardening_test PRIVATE undertow ${CMAKE_DL_LIBS})
add_dependencies(hardening_test undertow_uniform undertow_waves undertow_currents)

# Issue 18 item 3: the tools' file doors against a FIFO, /dev/zero and a folder.
set(_mujoco_host "")
if(TARGET undertow_mujoco_host)
  set(_mujoco_host $<TARGET_FILE:undertow_mujoco_host>)
endif()
add_test(NAME cli_file_doors_refuse_fifos_devices_and_folders
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_file_doors.sh $<TARGET_FILE:undertow_cli>
          $<TARGET_FILE:mesh2forces> ${PROJECT_SOURCE_DIR} ${_mujoco_host})
set_tests_properties(cli_file_doors_refuse_fifos_devices_and_folders PROPERTIES TIMEOUT 300)

# Issue 18 item 17: no file replaced without --force, failed writes exit 1
# and leave nothing.
add_test(NAME cli_outputs_never_destroy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs_never_destroy.sh $<TARGET_FILE:undertow_cli>
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mesh2forces>)
set_tests_properties(cli_outputs_never_destroy PROPERTIES TIMEOUT 600)

# Issue 13: mesh2forces prints both settings and the radiation matrices.
add_test(NAME mesh2forces_compare_and_radiation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh2forces_compare.sh $<TARGET_FILE:mesh2forces>)

# The 3-D solution's disk cache gives the bits of a solve, and survives damage.
add_test(NAME flow_cache_gives_the_same_bits
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flow_cache.sh $<TARGET_FILE:mesh2forces>)

undertow_add_gtest(waves_database_test waves_database_test.cpp)
target_link_libraries(waves_database_test PRIVATE undertow)
target_compile_definitions(waves_database_test PRIVATE UNDERTOW_SHARED_BEM="${PROJECT_SOURCE_DIR}/../shared/bem")
add_dependencies(waves_database_test undertow_waves)
undertow_add_gtest(radiation_state_space_test radiation_state_space_test.cpp)
target_link_libraries(radiation_state_space_test PRIVATE undertow)
target_include_directories(radiation_state_space_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(radiation_state_space_test undertow_waves undertow_vortex)
