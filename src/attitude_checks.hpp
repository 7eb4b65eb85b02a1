// Validation of one lane's rotational state, shared by swarm_state::set_attitude,
// the CSV reader and the propagator, so all three accept the same inputs and
// say the same thing about the others (internal).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "swarmprop/lane_status.hpp"

namespace swarmprop::detail {

// Names of the attitude components, as the CSV columns spell them.
inline constexpr std::array<std::string_view, attitude_component_count> attitude_column_names{
    "qw", "qx", "qy", "qz", "wx", "wy", "wz", "I1", "I2", "I3", "tx", "ty", "tz", "damping"};

struct attitude_issue {
    std::string column;   // the column(s) at fault, e.g. "I3" or "qw,qx,qy,qz"
    std::string message;  // what is wrong, naming the value(s)
};

// values in attitude_component order. Nothing when they describe a rigid body:
// all finite, | |q| - 1 | <= unit_quaternion_tolerance, I1..I3 > 0 with
// I_i <= I_j + I_k (principal moments of any mass distribution), damping >= 0.
std::optional<attitude_issue> check_attitude(const std::array<double, attitude_component_count>& values);

}  // namespace swarmprop::detail
