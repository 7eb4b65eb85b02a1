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

// printable(text) between `quote`s (none: empty); long text (a binary file
// read by mistake, a runaway id) is cut at 60 bytes, at the start of a UTF-8
// character, and its length given, so that it does not flood the terminal.
inline std::string abridged(std::string_view text, std::string_view quote = {}) {
    constexpr std::size_t limit = 60;
    std::string out(quote);
    if (text.size() <= limit) return out + printable(text) + std::string(quote);
    std::size_t cut = limit;
    // Back to the start of a character: continuation bytes are 10xxxxxx
    // (at most 3 of them in UTF-8).
    while (cut > limit - 3 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return out + printable(text.substr(0, cut)) + "..." + std::string(quote) + " (" +
           std::to_string(text.size()) + " characters)";
}

// A field's text in double quotes, cut as by abridged().
inline std::string shown(std::string_view text) {
    return abridged(text, "\"");
}

// A name (an id, a column name) in single quotes, cut as by abridged().
inline std::string named(std::string_view text) {
    return abridged(text, "'");
}

}  // namespace swarmprop::detail
