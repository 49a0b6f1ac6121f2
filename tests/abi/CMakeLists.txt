# Deliberately broken plugins, for the loader's refusal tests.
function(undertow_bad_plugin name)
  add_library(${name} MODULE bad_plugins/${name}.cpp)
  target_link_libraries(${name} PRIVATE undertow_headers)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bad_plugins PREFIX "lib")
endfunction()
undertow_bad_plugin(version_out_of_range)
undertow_bad_plugin(throws_everywhere)
undertow_bad_plugin(missing_symbol)
undertow_bad_plugin(old_interface)

undertow_add_gtest(abi_handshake_test handshake_test.cpp)
target_link_libraries(abi_handshake_test PRIVATE undertow_headers ${CMAKE_DL_LIBS})
add_dependencies(abi_handshake_test undertow_uniform)

# A C99 host: includes every public header and calls every entry point
# through dlopen, with no Undertow library linked.
add_executable(abi_c99_host c99_host.c)
target_link_libraries(abi_c99_host PRIVATE undertow_headers ${CMAKE_DL_LIBS})
set_target_properties(abi_c99_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(abi_c99_host PRIVATE -pedantic-errors -Werror)
add_dependencies(abi_c99_host undertow_uniform)
if(UNDERTOW_SANITIZE)
  # The plugins are C++: under UBSan they need the C++ part of its runtime,
  # which only the C++ driver links into an executable.
  set_target_properties(abi_c99_host PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_test(NAME abi_c99_host COMMAND abi_c99_host ${UNDERTOW_PLUGIN_DIR}/libundertow_uniform.so)

# The ABI gate: abidiff against the committed baseline, and the exported
# symbol lists.
find_program(ABIDIFF abidiff)
find_program(ABIDW abidw)
if(ABIDIFF AND ABIDW)
  add_test(NAME abi_gate
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.sh ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR})
else()
  message(WARNING "abigail-tools not found: the ABI gate test is not built")
endif()

# The C compiler's layout of env.h's structs, for the Python package's test.
add_executable(abi_struct_layout struct_layout.c)
target_link_libraries(abi_struct_layout PRIVATE undertow_headers)
if(UNDERTOW_SANITIZE)
  set_target_properties(abi_struct_layout PROPERTIES LINKER_LANGUAGE CXX)
endif()

# A threaded C host: threads that open, use and close every plugin at once,
# and end (tests/abi/threaded_host.c). Named for the TSan stage's filter.
add_executable(abi_threaded_host threaded_host.c)
target_link_libraries(abi_threaded_host PRIVATE undertow_headers Threads::Threads ${CMAKE_DL_LIBS})
add_dependencies(abi_threaded_host undertow_uniform undertow_vortex undertow_currents undertow_waves
                 undertow-netcdf-probe)
if(UNDERTOW_SANITIZE)
  set_target_properties(abi_threaded_host PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_test(NAME Concurrency.threaded_c_host_every_plugin
         COMMAND abi_threaded_host ${UNDERTOW_PLUGIN_DIR} ${PROJECT_SOURCE_DIR}/../shared)
