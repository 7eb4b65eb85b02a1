#include "cli/values.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "cli/cli_error.hpp"
#include "io/strict_number.hpp"

namespace swarmprop::cli {

namespace {

std::string prefix(std::string_view option, std::string_view text) {
    return "--" + std::string(option) + " \"" + std::string(text) + "\": ";
}

// A finite double, or a usage error naming the option and the text.
double finite_number(std::string_view text, std::string_view option) {
    double value = 0.0;
    switch (detail::parse_double(text, value)) {
    case detail::number_status::ok:
        break;
    case detail::number_status::out_of_range:
        throw usage_error(prefix(option, text) + "is out of the range of a double");
    case detail::number_status::not_a_number:
        throw usage_error(prefix(option, text) + "is not a number");
    }
    if (!std::isfinite(value)) throw usage_error(prefix(option, text) + "must be finite");
    return value;
}

}  // namespace

double positive_number(std::string_view text, std::string_view option) {
    const double value = finite_number(text, option);
    if (!(value > 0.0)) throw usage_error(prefix(option, text) + "must be greater than 0");
    return value;
}

double non_negative_number(std::string_view text, std::string_view option) {
    const double value = finite_number(text, option);
    if (!(value >= 0.0)) throw usage_error(prefix(option, text) + "must not be negative");
    return value;
}

unsigned positive_integer(std::string_view text, std::string_view option) {
    std::uint64_t value = 0;
    if (detail::parse_unsigned(text, value) != detail::number_status::ok || value == 0 ||
        value > std::numeric_limits<unsigned>::max()) {
        throw usage_error(prefix(option, text) + "must be a positive integer");
    }
    return static_cast<unsigned>(value);
}

std::uint64_t unsigned_integer(std::string_view text, std::string_view option) {
    std::uint64_t value = 0;
    switch (detail::parse_unsigned(text, value)) {
    case detail::number_status::ok:
        return value;
    case detail::number_status::out_of_range:
        throw usage_error(prefix(option, text) + "is larger than 18446744073709551615");
    case detail::number_status::not_a_number:
        break;
    }
    throw usage_error(prefix(option, text) + "must be a non-negative integer");
}

}  // namespace swarmprop::cli
