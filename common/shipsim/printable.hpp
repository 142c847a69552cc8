// User text as a one-line error message may echo it.
#pragma once

#include <cstddef>
#include <string>

namespace shipsim {

// `text` with each byte that is not printable (control characters, DEL, C1 controls, bytes that
// are not well-formed UTF-8) as \xNN, and at most `max_chars` characters (a character is a byte,
// an escape or a UTF-8 sequence), the rest cut to "...". Every error line the tools print goes
// through it (guarded_main), so a binary file's bytes cannot split it on a terminal.
std::string printable(const std::string& text, std::size_t max_chars = std::string::npos);

}  // namespace shipsim
