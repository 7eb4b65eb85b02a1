// Per-lane status codes and component names of the structure-of-arrays state.
// Kept apart from state.hpp so that the SIMD kernels see no Eigen (kernels/
// must not share inline functions with baseline code).
#pragma once

#include <cstdint>

#include "swarmprop/export.hpp"

namespace swarmprop {

// Outcome of a lane. Anything but `ok` is frozen: its state stays as it was
// after its last good step and it is skipped by later steps.
enum class lane_status : std::uint8_t {
    ok = 0,
    nonfinite = 1,  // a step produced a NaN or infinity
    impact = 2,     // the lane's distance fell below the central body's radius
    decayed = 3,    // the lane's geodetic height fell below environment_options::decay_altitude
    // An element set SGP4 refused (Vallado, Crawford, Hujsak & Kelso 2006,
    // AIAA 2006-6753, "error codes"): the value is 10 + the model's code;
    // such a lane never had a state (it holds NaN) and is never propagated.
    sgp4_mean_eccentricity = 11,       // 1: mean e outside [-0.001, 1)
    sgp4_mean_motion = 12,             // 2: mean motion <= 0
    sgp4_perturbed_eccentricity = 13,  // 3: e after the lunar-solar periodics outside [0, 1]
    sgp4_semi_latus_rectum = 14,       // 4: p < 0
    sgp4_suborbital = 15,              // 5: not raised by the model (Rev06 dropped it)
    sgp4_decayed = 16,                 // 6: radius below one Earth radius
    padding = 255,  // not an object: SIMD padding
};

SWARMPROP_API const char* lane_status_name(lane_status s) noexcept;

// The SGP4 error code (1-6) of an sgp4_* status, 0 for every other status.
constexpr int sgp4_error_code(lane_status s) noexcept {
    const int v = static_cast<int>(s);
    return v >= 11 && v <= 16 ? v - 10 : 0;
}

// The per-lane arrays. `a0` is the constant extra acceleration of SPEC section 1.
// `stabilised_steps` counts the steps a lane took in stabilised (Encke) mode;
// the propagator adds to it (a double: exact up to 2^53, the step limit).
// `event_time`: for a lane that stopped with status impact, the time (on the
// propagator's time axis, seconds since the epoch) at which it met the
// surface, refined inside the step; +infinity (never) for every other lane.
enum class component : int { x, y, z, vx, vy, vz, ax0, ay0, az0, stabilised_steps, event_time };
inline constexpr int component_count = 11;

// The optional per-lane rotational state (SPEC section 5): orientation q
// (unit quaternion, scalar first, body to inertial), angular velocity w in the
// body's principal axes (rad/s), principal moments I1..I3 (kg m^2), constant
// body-frame torque t (tau0, N m) and the gravity-gradient damping (N m s).
enum class attitude_component : int { qw, qx, qy, qz, wx, wy, wz, I1, I2, I3, tx, ty, tz, damping };
inline constexpr int attitude_component_count = 14;

// The optional per-lane area-to-mass ratios of SPEC section 8 (m^2/kg):
// cd_area_mass = C_D A / m (drag), cr_area_mass = C_R A / m (solar radiation
// pressure); 0 = that force is off for the lane.
enum class area_mass_component : int { cd_area_mass, cr_area_mass };
inline constexpr int area_mass_component_count = 2;

}  // namespace swarmprop
