#include "area_mass_checks.hpp"

#include <cmath>
#include <cstdio>

namespace swarmprop::detail {

std::optional<std::string> check_area_mass(double value) {
    if (std::isfinite(value) && value >= 0.0) return std::nullopt;
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    // A negative C A / m would push the object the wrong way (drag adding energy).
    return std::string(text) + (std::isfinite(value) ? " m^2/kg is negative (0 = no force; C A / m is >= 0)"
                                                     : " is not finite");
}

}  // namespace swarmprop::detail
