# The bare LCM round trip: the floor every cross-process force call stands on.
add_executable(shipsim-lcm-rtt lcm_rtt/lcm_rtt.cpp)
target_link_libraries(shipsim-lcm-rtt PRIVATE shipsim_lcm shipsim_warnings)
