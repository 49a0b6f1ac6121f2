# Each plugin's model library shows tools and other plugins only its
# include/undertow/<plugin>/ folder; the rest of the folder is private to the
# plugin. White-box unit tests reach the private folder through
# undertow_<plugin>_internals, and nothing else may (tests/layout checks it).
function(undertow_model_interface name)
  target_include_directories(undertow_${name}_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_library(undertow_${name}_internals INTERFACE)
  target_include_directories(undertow_${name}_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(undertow_${name}_internals INTERFACE undertow_${name}_model)
endfunction()

add_subdirectory(uniform)
add_subdirectory(vortex)
add_subdirectory(currents)
add_subdirectory(waves)
