# shipsim_hull: geometry, hydrostatics, Froude-Krylov, radiation, manoeuvring, rudder (no LCM).
add_library(shipsim_hull hull_geometry.cpp hull_mesh.cpp froude_krylov.cpp hydrostatics.cpp
  strip_theory.cpp manoeuvring.cpp hull_model.cpp)
target_include_directories(shipsim_hull PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_hull PUBLIC shipsim_common shipsim_wave PRIVATE shipsim_warnings)

add_executable(shipsim-hull node/main.cpp)
target_link_libraries(shipsim-hull PRIVATE shipsim_hull shipsim_lcm shipsim_warnings)
