// The Harris-Priester atmosphere with its diurnal bulge (`--atmosphere
// harris-priester`), internal. Montenbruck, O., Gill, E. (2000), "Satellite
// Orbits", Springer, sec. 3.5.2, eqs. (3.104)-(3.106) and Table 3.8, whose
// coefficients are for mean solar activity (the book's words; no F10.7 value
// is claimed here). Valid, like the table, for 100 km < h < 1000 km;
// outside the density is 0, as in Montenbruck & Gill's own implementation
// (so drag stops abruptly at 1000 km, from ~1e-15 kg/m^3, and below 100 km,
// which the default decay altitude never reaches).
#pragma once

#include <Eigen/Core>
#include <span>

namespace swarmprop::detail {

// Lag of the bulge's apex behind the sub-solar point, eastwards (M&G: 30 deg,
// the density maximum at about 14 h local time).
inline constexpr double harris_priester_lag_deg = 30.0;

// Exponent n of cos^n(psi/2). M&G: "n = 2 for low-inclination orbits, n = 6
// for polar orbits". swarmprop's default is 6: most of low-orbit traffic
// (sun-synchronous and 53-deg-plus shells, breakup debris of such parents) is
// at high inclination; environment_options lets a run choose 2..6.
inline constexpr double harris_priester_default_exponent = 6.0;

// kg/m^3 at geodetic height h (m) for the Earth-fixed position r_itrs and the
// Sun's Earth-fixed position sun_itrs (any length unit; only its direction
// counts). The apex direction is the Sun's rotated by the lag about the ITRS
// z axis (the pole): declination kept, longitude + lag.
double harris_priester_density(double height, const Eigen::Vector3d& r_itrs, const Eigen::Vector3d& sun_itrs,
                               double exponent = harris_priester_default_exponent) noexcept;

// The table's two profiles alone (kg/m^3): antapex (minimum) and apex (maximum)
// density at h, 0 outside (100 km, 1000 km). For tests.
double harris_priester_minimum(double height) noexcept;
double harris_priester_maximum(double height) noexcept;

// The table itself (Table 3.8): heights and the two densities, g/km^3
// (= 1e-12 kg/m^3), ascending in height; for the kernels' layers
// (atmosphere_layers.cpp).
struct harris_priester_row {
    double h_km;
    double rho_min;  // antapex
    double rho_max;  // apex
};
std::span<const harris_priester_row> harris_priester_table() noexcept;

}  // namespace swarmprop::detail
