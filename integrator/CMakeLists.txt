# shipsim_integrator: ODE interface, tableau registry, steppers, ship dynamics, the lock-step run
# (no LCM).
add_library(shipsim_integrator integrator.cpp butcher_tableaux.cpp explicit_rk.cpp methods.cpp
  ship_dynamics.cpp simulation.cpp)
target_include_directories(shipsim_integrator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_integrator PUBLIC shipsim_common PRIVATE shipsim_warnings)

# The process network's master clock.
add_executable(shipsim-integrator node/main.cpp)
target_link_libraries(shipsim-integrator PRIVATE shipsim_integrator shipsim_lcm shipsim_warnings)

# The same libraries in one process, writing the same log format.
add_executable(shipsim-run run/main.cpp)
target_include_directories(shipsim-integrator PRIVATE node)
target_include_directories(shipsim-run PRIVATE node)
target_link_libraries(shipsim-run PRIVATE shipsim_integrator shipsim_hull shipsim_wave
  shipsim_autopilot shipsim_lcm shipsim_logger shipsim_warnings)
