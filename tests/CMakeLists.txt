find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests need, passed as definitions so no test guesses a layout.
set(UNDERTOW_TEST_DEFS
  UNDERTOW_PLUGIN_DIR="${UNDERTOW_PLUGIN_DIR}"
  UNDERTOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UNDERTOW_BAD_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/abi/bad_plugins")

function(undertow_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE ${UNDERTOW_TEST_DEFS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(unit)
add_subdirectory(abi)
add_subdirectory(integration)
add_subdirectory(fuzz)
add_subdirectory(soak)
if(TARGET undertow_ros)
  add_subdirectory(ros)
endif()
if(TARGET undertow_gz)
  add_subdirectory(gz)
endif()
if(UNDERTOW_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The layering rules of docs/architecture.md, from the compile commands.
add_test(NAME layout_rules
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# Formatting is part of the contract: clang-format with the repository's style.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check
    COMMAND bash -c "git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | xargs ${CLANG_FORMAT} --dry-run -Werror"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# A user's project against the installed SDK, the build tree and pkg-config
# (plain builds only: a sanitized libundertow needs the sanitizer runtime).
if(NOT UNDERTOW_SANITIZE AND NOT UNDERTOW_FUZZ)
  add_test(NAME external_cmake_project
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external/run_external.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()
