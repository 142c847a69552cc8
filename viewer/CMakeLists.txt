# shipsim-view: the browser view (docs: USER_GUIDE "Seeing the ship"). The page's sources are in
# page/, three.js is vendored in third_party/three (pinned, checksummed; README there), the page is
# inlined at build time (inline_page.cmake) and built into the tool.
set(SHIPSIM_THREE_JS ${CMAKE_CURRENT_SOURCE_DIR}/third_party/three/three.module.min.js)
set(SHIPSIM_THREE_SHA256 08fd7545d13d2c7fb65ab691530a802dafefd638596501854f267d0fb13c39e7)  # three 0.170.0
set(SHIPSIM_PAGE ${CMAKE_CURRENT_BINARY_DIR}/shipsim_view_page.html)
set(page_sources ${CMAKE_CURRENT_SOURCE_DIR}/page/view.html ${CMAKE_CURRENT_SOURCE_DIR}/page/view.css
  ${CMAKE_CURRENT_SOURCE_DIR}/page/view.js)
add_custom_command(OUTPUT ${SHIPSIM_PAGE}
  COMMAND ${CMAKE_COMMAND} -DTHREE=${SHIPSIM_THREE_JS} -DTHREE_SHA256=${SHIPSIM_THREE_SHA256}
    -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/page/view.html -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/page/view.css
    -DJS=${CMAKE_CURRENT_SOURCE_DIR}/page/view.js -DOUT=${SHIPSIM_PAGE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake
  DEPENDS ${page_sources} ${SHIPSIM_THREE_JS} ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake
  COMMENT "Inlining three.js and the page into shipsim_view_page.html" VERBATIM)
add_custom_target(shipsim_view_page DEPENDS ${SHIPSIM_PAGE})

# The view's data from logs and messages (no LCM transport), and the page.
add_library(shipsim_viewer view_data.cpp page_html.cpp)
target_include_directories(shipsim_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/common/lcm)
target_link_libraries(shipsim_viewer PUBLIC shipsim_logger shipsim_hull shipsim_lcmtypes PRIVATE shipsim_warnings)
set_source_files_properties(page_html.cpp PROPERTIES OBJECT_DEPENDS ${SHIPSIM_PAGE}
  COMPILE_DEFINITIONS SHIPSIM_PAGE_HTML=${SHIPSIM_PAGE})
add_dependencies(shipsim_viewer shipsim_view_page)

add_executable(shipsim-view main.cpp live_server.cpp)
target_link_libraries(shipsim-view PRIVATE shipsim_viewer shipsim_lcm shipsim_warnings Threads::Threads)
# GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Beast's HTTP parser (boost::optional in
# basic_parser::content_length, /usr/include/boost/beast/http/impl/basic_parser.hpp) once the
# sanitizers change inlining; the warning is in Boost's code, not ours, so it is off for this file.
set_source_files_properties(live_server.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
