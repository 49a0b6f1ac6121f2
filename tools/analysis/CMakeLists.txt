# Analyses of measured currents shared by diagnose and the figure tool:
# harmonic fits of a record, the vortex field's statistics against data.
add_library(undertow_analysis STATIC harmonic_fit.cpp residual_spectrum.cpp tidal_ellipse.cpp
                                   vortex_calibration.cpp)
target_include_directories(undertow_analysis PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(undertow_analysis PUBLIC undertow_currents_model undertow_vortex_model Eigen3::Eigen)
