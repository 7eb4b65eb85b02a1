// How the readers echo a file's own text in their messages (internal to the
// I/O code): control bytes are written as escapes, so a NUL cannot cut a
// message short where it is printed as a C string, and a carriage return or
// escape sequence cannot rewrite the terminal line that names the problem.
#pragma once

#include <string>
#include <string_view>

namespace swarmprop::detail {

// `text` with bytes below 0x20 and 0x7F written as \t, \r, \n or \xHH
// (a backslash stays as it is).
std::string printable(std::string_view text);

// printable(text) in double quotes; long text (a binary file read by
// mistake) is cut at 60 bytes and its length given, so that it does not
// flood the terminal.
std::string shown(std::string_view text);

}  // namespace swarmprop::detail
