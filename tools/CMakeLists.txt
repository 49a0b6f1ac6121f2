# The tools wing: what uses plugins. It sits above plugins/ and reaches each
# plugin's model library through its include/undertow/<plugin>/ interface only.
if(UNDERTOW_BUILD_FIGURES)
  add_subdirectory(render)
endif()
add_subdirectory(host)
add_subdirectory(output)
add_subdirectory(model_file)
add_subdirectory(analysis)
add_subdirectory(diagnose)
add_subdirectory(cli)
add_subdirectory(mesh2forces)
add_subdirectory(figures)
add_subdirectory(ros)
add_subdirectory(gz)

# The main job (scripts/demo.sh): the loader, the plugins and the tools, and
# nothing of the tests, benchmarks or examples.
add_custom_target(undertow_main_job)
add_dependencies(undertow_main_job undertow undertow_uniform undertow_vortex undertow_currents
                 undertow_waves undertow_cli mesh2forces undertow_python undertow-netcdf-probe)
if(TARGET undertow_figures)
  add_dependencies(undertow_main_job undertow_figures)
endif()
foreach(t undertow_ros undertow_gz)
  if(TARGET ${t})
    add_dependencies(undertow_main_job ${t})
  endif()
endforeach()
