# The Rust crates build offline against Debian's librust-*-dev crates with
# Debian's cargo; their tests load the plugins of this build tree.
find_program(UNDERTOW_CARGO cargo PATHS /usr/bin NO_DEFAULT_PATH)
if(UNDERTOW_CARGO AND UNDERTOW_BUILD_TESTS AND NOT UNDERTOW_SANITIZE AND NOT UNDERTOW_FUZZ)
  add_test(NAME example_rust_cargo_test
    COMMAND ${CMAKE_COMMAND} -E env UNDERTOW_PLUGIN_DIR=${UNDERTOW_PLUGIN_DIR}
            CARGO_TARGET_DIR=${CMAKE_BINARY_DIR}/rust-target
            ${UNDERTOW_CARGO} test --offline --quiet --examples --tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(example_rust_cargo_test PROPERTIES TIMEOUT 900)
  add_test(NAME example_rust_drift
    COMMAND ${CMAKE_COMMAND} -E env UNDERTOW_PLUGIN_DIR=${UNDERTOW_PLUGIN_DIR}
            CARGO_TARGET_DIR=${CMAKE_BINARY_DIR}/rust-target
            ${UNDERTOW_CARGO} run --offline --quiet --example drift
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(example_rust_drift PROPERTIES DEPENDS example_rust_cargo_test TIMEOUT 900)
elseif(NOT UNDERTOW_CARGO)
  message(STATUS "Debian's cargo not found: the Rust examples are not tested")
endif()
