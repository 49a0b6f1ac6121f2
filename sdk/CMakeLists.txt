# The public C headers, for everything that talks to the boundary.
add_library(undertow_headers INTERFACE)
target_include_directories(undertow_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)

# The plugin author's helper: linked statically into every plugin, so each
# plugin library is self-contained and exports only the env_* names.
add_library(undertow_plugin_sdk STATIC
  src/boundary.cpp
  src/config.cpp
  src/sdf_config.cpp
  src/logger.cpp)
target_include_directories(undertow_plugin_sdk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
target_link_libraries(undertow_plugin_sdk PUBLIC undertow_headers nlohmann_json::nlohmann_json
                      PRIVATE tinyxml2::tinyxml2)

# libundertow.so: the loader.
add_library(undertow SHARED src/loader/loader.cpp src/loader/elf_check.cpp)
target_link_libraries(undertow PUBLIC undertow_headers PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(undertow PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1)
target_link_options(undertow PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/abi/libundertow.map ${UNDERTOW_NO_UNDEFINED})
set_property(TARGET undertow APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/abi/libundertow.map)

# Builds one plugin library libundertow_<name>.so into the plugin folder.
function(undertow_add_plugin name)
  set(target undertow_${name})
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE undertow_plugin_sdk)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UNDERTOW_PLUGIN_DIR})
  target_link_options(${target} PRIVATE
    -Wl,--version-script=${PROJECT_SOURCE_DIR}/abi/plugin.map ${UNDERTOW_NO_UNDEFINED})
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/abi/plugin.map)
endfunction()

# The figure renderer: OSMesa (offscreen OpenGL), FreeType, libpng.
if(UNDERTOW_BUILD_FIGURES)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_package(Freetype REQUIRED)
  find_package(PNG REQUIRED)
  add_library(undertow_render STATIC render/canvas.cpp render/axes.cpp)
  target_include_directories(undertow_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
  target_link_libraries(undertow_render PUBLIC PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
endif()
add_subdirectory(diagnose)
