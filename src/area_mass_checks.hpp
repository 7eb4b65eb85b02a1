// Validation of one lane's area-to-mass ratios (SPEC section 8), shared by
// swarm_state::set_area_mass and the CSV reader so both accept the same
// values and say the same thing about the others (internal).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "swarmprop/lane_status.hpp"

namespace swarmprop::detail {

// Names of the area-to-mass components, as the CSV columns spell them.
inline constexpr std::array<std::string_view, area_mass_component_count> area_mass_column_names{"cd_area_mass",
                                                                                                "cr_area_mass"};

// Nothing when `value` (m^2/kg) is finite and >= 0 (0 = the force is off);
// else what is wrong, naming the value.
std::optional<std::string> check_area_mass(double value);

}  // namespace swarmprop::detail
