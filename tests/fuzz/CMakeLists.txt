# Fuzz targets. Each is built twice: as a replay program that runs the
# committed corpus (and every crash found) in ctest with any compiler, and,
# with -DUNDERTOW_FUZZ=ON under clang, as a libFuzzer binary for
# tests/fuzz/run_fuzzers.sh.
set(UNDERTOW_FUZZ_DEFS UNDERTOW_PLUGIN_DIR="${UNDERTOW_PLUGIN_DIR}")
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(undertow_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;CORPUS;DEPENDS" ${ARGN})
  add_executable(${name}_replay ${F_SOURCES} replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${F_LIBS} ${CMAKE_DL_LIBS})
  target_compile_definitions(${name}_replay PRIVATE ${UNDERTOW_FUZZ_DEFS})
  if(F_DEPENDS)
    add_dependencies(${name}_replay ${F_DEPENDS})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND ${name}_replay ${F_CORPUS})
  if(UNDERTOW_FUZZ)
    add_executable(${name} ${F_SOURCES})
    target_link_libraries(${name} PRIVATE ${F_LIBS} ${CMAKE_DL_LIBS})
    target_compile_definitions(${name} PRIVATE ${UNDERTOW_FUZZ_DEFS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    if(F_DEPENDS)
      add_dependencies(${name} ${F_DEPENDS})
    endif()
  endif()
endfunction()

undertow_fuzz_target(fuzz_config SOURCES fuzz_config.cpp LIBS undertow_headers nlohmann_json::nlohmann_json
  CORPUS ${corpus}/config DEPENDS undertow_uniform undertow_vortex undertow_currents undertow_waves)
undertow_fuzz_target(fuzz_sdf SOURCES fuzz_sdf.cpp LIBS undertow_plugin_sdk CORPUS ${corpus}/sdf)
undertow_fuzz_target(fuzz_eval SOURCES fuzz_eval.cpp LIBS undertow_headers
  CORPUS ${corpus}/eval DEPENDS undertow_uniform undertow_vortex undertow_currents undertow_waves)
undertow_fuzz_target(fuzz_files SOURCES fuzz_files.cpp LIBS undertow_currents_internals
  CORPUS ${corpus}/netcdf ${corpus}/csv ${corpus}/station)
undertow_fuzz_target(fuzz_mesh SOURCES fuzz_mesh.cpp LIBS undertow_waves_model CORPUS ${corpus}/mesh)
undertow_fuzz_target(fuzz_slice SOURCES fuzz_slice.cpp LIBS undertow_waves_model CORPUS ${corpus}/slice)
undertow_fuzz_target(fuzz_records SOURCES fuzz_records.cpp LIBS undertow_diagnose CORPUS ${corpus}/records)
undertow_fuzz_target(fuzz_config_tree SOURCES fuzz_config_tree.cpp LIBS undertow_headers nlohmann_json::nlohmann_json
  CORPUS ${corpus}/config_tree DEPENDS undertow_uniform undertow_vortex undertow_currents undertow_waves)
undertow_fuzz_target(fuzz_database SOURCES fuzz_database.cpp LIBS undertow_waves_model CORPUS ${corpus}/database)
undertow_fuzz_target(fuzz_flow_cache SOURCES fuzz_flow_cache.cpp LIBS undertow_waves_internals CORPUS ${corpus}/flow_cache)
