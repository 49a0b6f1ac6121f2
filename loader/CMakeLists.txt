# libundertow.so: the loader a host links to find, check and open plugins.
# It sits beside the plugin SDK, not inside it: no plugin links it.
add_library(undertow SHARED loader.cpp elf_check.cpp radiation_fit.cpp radiation_api.cpp)
target_link_libraries(undertow PUBLIC undertow_headers PRIVATE ${CMAKE_DL_LIBS} Eigen3::Eigen)
# The process's NetCDF lock, loaded with the loader: a plugin opened through
# /proc/self/fd/N has no $ORIGIN to find it by, and ld.so satisfies the
# plugin's need for it by the soname already loaded.
target_link_libraries(undertow PRIVATE "-Wl,--push-state,--no-as-needed" undertow_netcdf_lock
                      "-Wl,--pop-state")
# The SDK's header-only message store (recent_messages.hpp), nothing linked.
target_include_directories(undertow PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
set_target_properties(undertow PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1 INSTALL_RPATH "$ORIGIN")
target_link_options(undertow PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/abi/libundertow.map ${UNDERTOW_NO_UNDEFINED})
set_property(TARGET undertow APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/abi/libundertow.map)
