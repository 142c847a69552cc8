// The page (viewer/page/*, three.js inlined by inline_page.cmake), built into the program.
#pragma once

#include <string_view>

namespace shipsim::view {
// Holds the slot __SHIPSIM_VIEW_DATA__ where page_with_data puts the run's JSON.
std::string_view page_html();
}  // namespace shipsim::view
