#include "io/message_text.hpp"

namespace swarmprop::detail {

std::string printable(std::string_view text) {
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

std::string shown(std::string_view text) {
    constexpr std::size_t limit = 60;
    std::string out = "\"";
    out += printable(text.substr(0, limit));
    if (text.size() <= limit) return out + "\"";
    return out + "...\" (" + std::to_string(text.size()) + " characters)";
}

}  // namespace swarmprop::detail
