// Frames for output: the propagator works in GCRS; sampled trajectories may be
// written in TEME (SGP4's frame) or the Earth-fixed ITRS (ground tracks).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "swarmprop/export.hpp"

namespace swarmprop {

enum class output_frame { gcrs, teme, itrs };

// "gcrs", "teme", "itrs"; nullopt for anything else.
SWARMPROP_API std::optional<output_frame> parse_output_frame(std::string_view name) noexcept;
SWARMPROP_API const char* output_frame_name(output_frame frame) noexcept;

// Positions (m) and velocities (m/s) of n lanes in GCRS at TT = epoch_tt1 +
// epoch_tt2 + t / 86400 (a two-part JD plus seconds, as force_model holds the
// epoch), rewritten in place in `frame`:
//   gcrs: unchanged;
//   teme: r' = M^T r, v' = M^T v, M the TEME -> GCRS rotation of SGP4's
//     frame (IAU 1976/1980 precession-nutation and the equation of the
//     equinoxes, through ERFA; src/elsets/teme.hpp); TEME's own rotation,
//     < 1e-11 rad/s, is neglected as Vallado et al. (2006) do;
//   itrs: r' = R r, v' = R v - omega x r', R = eraC2t06a (IAU 2006/2000A,
//     xp = yp = 0, UT1 = UTC: SPEC section 8, src/environment/earth_orientation.hpp)
//     and omega the Earth's rotation about the ITRS z axis at the rate of the
//     Earth rotation angle, 2 pi * 1.00273781191135448 / 86400 rad/s (IERS
//     Conventions 2010, eq. 5.15); the precession-nutation and polar motion
//     rates (< 1e-11 rad/s) are neglected.
// The spans must all have n elements (input_error otherwise).
SWARMPROP_API void convert_from_gcrs(output_frame frame, double epoch_tt1, double epoch_tt2, double t,
                                     std::span<double> x, std::span<double> y, std::span<double> z,
                                     std::span<double> vx, std::span<double> vy, std::span<double> vz);

}  // namespace swarmprop
