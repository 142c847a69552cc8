# shipsim_logger: reading logs by fingerprint, summaries, CSV, and writing logs (shipsim-run).
add_library(shipsim_logger log_reader.cpp)
target_include_directories(shipsim_logger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_logger PUBLIC shipsim_common shipsim_lcmtypes PRIVATE shipsim_warnings)

add_executable(shipsim-log main.cpp)
target_link_libraries(shipsim-log PRIVATE shipsim_logger shipsim_warnings)
