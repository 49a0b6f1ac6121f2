# The figure renderer: OSMesa (offscreen OpenGL), FreeType, libpng.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
add_library(undertow_render STATIC canvas.cpp axes.cpp)
target_include_directories(undertow_render PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(undertow_render PUBLIC PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
