# The Python package, importable from the build as PYTHONPATH=build/python:
# the sources are copied there on every build, with _location.py naming
# this build's libundertow.so and headers.
set(UNDERTOW_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
file(GLOB UNDERTOW_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/undertow/*.py)
file(WRITE ${UNDERTOW_PYTHON_DIR}/undertow_location.in
  "# Written by CMake: where this build's library and headers are.\n"
  "LIBRARY = \"$<TARGET_FILE:undertow>\"\n"
  "INCLUDE_DIR = \"${PROJECT_SOURCE_DIR}/include\"\n")
file(GENERATE OUTPUT ${UNDERTOW_PYTHON_DIR}/undertow/_location.py
  INPUT ${UNDERTOW_PYTHON_DIR}/undertow_location.in)
add_custom_target(undertow_python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${UNDERTOW_PYTHON_SOURCES} ${UNDERTOW_PYTHON_DIR}/undertow/
  DEPENDS ${UNDERTOW_PYTHON_SOURCES} undertow
  COMMENT "Python package in ${UNDERTOW_PYTHON_DIR}")

if(UNDERTOW_BUILD_TESTS AND NOT UNDERTOW_SANITIZE AND NOT UNDERTOW_FUZZ)
  set(UNDERTOW_PYTHON /usr/bin/python3) # Debian's, whose python3-* packages setup.sh installs
  execute_process(COMMAND ${UNDERTOW_PYTHON} -c "import cffi, numpy, xarray, distributed, pytest, netCDF4"
    RESULT_VARIABLE _python_missing OUTPUT_QUIET ERROR_QUIET)
  set(_python_env PYTHONPATH=${UNDERTOW_PYTHON_DIR} UNDERTOW_PLUGIN_PATH=${UNDERTOW_PLUGIN_DIR}
      UNDERTOW_STRUCT_LAYOUT=$<TARGET_FILE:abi_struct_layout> UNDERTOW_CLI=$<TARGET_FILE:undertow_cli>)
  if(_python_missing)
    # Not skipped in silence: the suite fails until the packages are there.
    add_test(NAME python_pytest COMMAND ${CMAKE_COMMAND} -E echo
      "Debian's python3-cffi, -numpy, -xarray, -distributed, -pytest, -netcdf4 are missing: run scripts/setup.sh")
    set_tests_properties(python_pytest PROPERTIES WILL_FAIL ON)
  else()
    add_test(NAME python_pytest
      COMMAND ${CMAKE_COMMAND} -E env ${_python_env}
              ${UNDERTOW_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_pytest PROPERTIES TIMEOUT 900)
    # Issue 29: an installable package, tested as a user installs it.
    add_test(NAME python_pip_install_in_a_fresh_venv
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(python_pip_install_in_a_fresh_venv PROPERTIES RESOURCE_LOCK python_source_tree)
  endif()
endif()

if(UNDERTOW_BUILD_TESTS AND NOT UNDERTOW_SANITIZE AND NOT UNDERTOW_FUZZ AND NOT _python_missing)
  add_test(NAME example_python_drift_ensemble
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${UNDERTOW_PYTHON_DIR}
            ${UNDERTOW_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/drift_ensemble.py
            --members 4 --hours 0.25 --out ${PROJECT_BINARY_DIR}/drift_ensemble.png --json
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(example_python_drift_ensemble PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"vehicle_arrival_probability\"")
endif()
