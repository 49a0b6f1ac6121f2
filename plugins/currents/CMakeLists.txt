find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)

# Data and composition terms, free of the ABI, for tests, tools and the plugin.
add_library(undertow_currents_model STATIC
  time_utc.cpp gridded_current.cpp netcdf_grid.cpp csv_grid.cpp tidal_constituents.cpp
  tidal_current.cpp depth_profile.cpp station_series.cpp composed_current.cpp currents_config.cpp
  ocean_terms.cpp)
undertow_model_interface(currents)
target_link_libraries(undertow_currents_model PUBLIC undertow_vortex_model undertow_plugin_sdk Eigen3::Eigen
                      undertow_netcdf_probe PRIVATE PkgConfig::NETCDF undertow_netcdf_lock)

undertow_add_plugin(currents plugin.cpp)
target_link_libraries(undertow_currents PRIVATE undertow_currents_model)
