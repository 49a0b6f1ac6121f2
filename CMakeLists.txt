cmake_minimum_required(VERSION 3.25)
project(undertow VERSION 0.1.0 DESCRIPTION "Ocean currents and wave loads for underwater-vehicle simulators"
        LANGUAGES C CXX)

# The ABI gate reads struct layouts from DWARF, so the default build keeps
# debug info next to optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(UNDERTOW_BUILD_TESTS "Build the test suite" ON)
option(UNDERTOW_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(UNDERTOW_BUILD_FIGURES "Build the OSMesa figure renderer and the figure tools" ON)
option(UNDERTOW_BUILD_EXAMPLES "Build the examples (C and Rust hosts, the MuJoCo host)" ON)
set(UNDERTOW_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address;undefined' or 'thread'")
option(UNDERTOW_FUZZ "Instrument for libFuzzer and build the fuzz targets (clang)" OFF)

# One folder per kind of output, so hosts know where plugins are: the loader
# looks for them in plugins/ beside libundertow.so.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(UNDERTOW_PLUGIN_DIR ${PROJECT_BINARY_DIR}/lib/plugins)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# Libraries must resolve every symbol at link time, except under sanitizers,
# whose runtime clang links into the executable only.
set(UNDERTOW_NO_UNDEFINED -Wl,--no-undefined)
if(UNDERTOW_SANITIZE)
  set(UNDERTOW_NO_UNDEFINED "")
  string(REPLACE ";" "," _san "${UNDERTOW_SANITIZE}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_san})
endif()
if(UNDERTOW_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

if(UNDERTOW_BUILD_TESTS)
  enable_testing() # before the folders, so that examples can add their tests
endif()

add_subdirectory(sdk)
add_subdirectory(loader)
add_subdirectory(meshes)
add_subdirectory(plugins)
add_subdirectory(tools)
add_subdirectory(python)
if(UNDERTOW_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
include(cmake/install.cmake)

if(UNDERTOW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
