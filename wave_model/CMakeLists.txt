# shipsim_wave: sea realisations and incident-wave kinematics (no LCM).
add_library(shipsim_wave wave_field.cpp spectrum.cpp realisation.cpp)
# No fused multiply-add contraction: a seed gives the same component table with any -march.
target_compile_options(shipsim_wave PRIVATE -ffp-contract=off)
target_include_directories(shipsim_wave PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_wave PUBLIC shipsim_common PRIVATE shipsim_warnings)

add_executable(shipsim-wave node/main.cpp)
target_link_libraries(shipsim-wave PRIVATE shipsim_wave shipsim_lcm shipsim_warnings)
