// Solar radiation pressure with the Earth's conical shadow (SPEC section 8;
// Montenbruck & Gill 2000, "Satellite Orbits", sec. 3.4.2), internal.
#pragma once

#include <Eigen/Core>

namespace swarmprop::detail {

// SPEC section 8's constants.
inline constexpr double solar_pressure_1au = 4.56e-6;  // P, N/m^2 at 1 AU (M&G eq. 3.69)
inline constexpr double sun_radius = 6.96e8;           // R_sun, m
inline constexpr double shadow_earth_radius = 6378137.0;  // R_E of the shadow cone, m

// Fraction nu of the Sun's disk visible from the object at r (GCRS, m), the
// Sun at r_sun (geocentric, m): 1 in sunlight, 0 in the umbra, between in
// the penumbra (and 1 - b^2/a_s^2 in an annular eclipse), the overlap of two
// flat disks of apparent radii a_s (Sun) and b (Earth) whose centres are c
// apart, as SPEC section 8 writes it.
double shadow_factor(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun) noexcept;

// a = nu P (AU/d)^2 C (r - r_sun)/d, d = |r - r_sun|, C = cr_area_mass
// (C_R A / m, m^2/kg).
Eigen::Vector3d srp_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun,
                                 double cr_area_mass) noexcept;

}  // namespace swarmprop::detail
