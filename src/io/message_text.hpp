// How swarmprop echoes a file's own text in its messages: control bytes (C0
// and DEL) are written as escapes, so that a NUL cannot cut a message short
// where it is printed as a C string and a carriage return or an ESC sequence
// cannot rewrite the terminal line that names the problem. (Bytes >= 0x80
// pass unchanged: they are UTF-8 in ids and names.) Header-only and inline
// because the CLI, which prints ids and column names too, cannot link the
// library's hidden internal symbols.
#pragma once

#include <string>
#include <string_view>

namespace swarmprop::detail {

// `text` with bytes below 0x20 and 0x7F written as \t, \r, \n or \xHH
// (a backslash stays as it is).
inline std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7F) {
            out.push_back(c);
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\n') {
            out += "\\n";
        } else {
            constexpr char hex[] = "0123456789abcdef";
            out += "\\x";
            out.push_back(hex[byte >> 4]);
            out.push_back(hex[byte & 0xF]);
        }
    }
    return out;
}

// printable(text) in double quotes; long text (a binary file read by
// mistake) is cut at 60 bytes and its length given, so that it does not
// flood the terminal.
inline std::string shown(std::string_view text) {
    constexpr std::size_t limit = 60;
    std::string out = "\"";
    out += printable(text.substr(0, limit));
    if (text.size() <= limit) return out + "\"";
    return out + "...\" (" + std::to_string(text.size()) + " characters)";
}

}  // namespace swarmprop::detail
