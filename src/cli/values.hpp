// Conversion of option values, with messages that name the option and the text.
#pragma once

#include <cstdint>
#include <string_view>

namespace swarmprop::cli {

// A finite number > 0, e.g. a step in seconds. Throws usage_error.
double positive_number(std::string_view text, std::string_view option);

// An integer >= 1 that fits `unsigned`, e.g. a thread count. Throws usage_error.
unsigned positive_integer(std::string_view text, std::string_view option);

// A finite number >= 0 (usage_error naming the option and text otherwise).
double non_negative_number(std::string_view text, std::string_view option);

// Any integer 0 .. 2^64-1, e.g. a seed. Throws usage_error.
std::uint64_t unsigned_integer(std::string_view text, std::string_view option);

}  // namespace swarmprop::cli
