#include "shipsim/page_html.hpp"

// The built page goes into .rodata as it is (about 0.7 MB: a string literal of it would be slow to
// compile); SHIPSIM_PAGE_HTML is its path, set by CMakeLists.txt, which also makes this file depend
// on it.
#define SHIPSIM_STR2(x) #x
#define SHIPSIM_STR(x) SHIPSIM_STR2(x)
__asm__(".section .rodata\n"
        ".balign 16\n"
        "shipsim_page_html_begin:\n"
        ".incbin \"" SHIPSIM_STR(SHIPSIM_PAGE_HTML) "\"\n"
        "shipsim_page_html_end:\n"
        ".previous\n");
extern "C" const char shipsim_page_html_begin[];
extern "C" const char shipsim_page_html_end[];

namespace shipsim::view {
std::string_view page_html() {
  return {shipsim_page_html_begin, static_cast<std::size_t>(shipsim_page_html_end - shipsim_page_html_begin)};
}
}  // namespace shipsim::view
