# shipsim_autopilot: heading control laws (no LCM).
add_library(shipsim_autopilot autopilot.cpp)
target_include_directories(shipsim_autopilot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_autopilot PUBLIC shipsim_common PRIVATE shipsim_warnings)

add_executable(shipsim-autopilot node/main.cpp)
target_link_libraries(shipsim-autopilot PRIVATE shipsim_autopilot shipsim_lcm shipsim_warnings)
