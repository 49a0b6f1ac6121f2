# Soak programs: run by hand (see docs/hardening.md), not by ctest.
add_executable(soak_currents soak_currents.cpp)
target_link_libraries(soak_currents PRIVATE undertow)

add_executable(soak_waves soak_waves.cpp)
target_link_libraries(soak_waves PRIVATE undertow)
add_dependencies(soak_waves undertow_waves)
