// Height above the WGS84 ellipsoid (SPEC section 8), internal.
#pragma once

#include <Eigen/Core>

namespace swarmprop::detail {

// WGS84 (NIMA TR8350.2, 3rd ed., 2000, Table 3.1), as eraGc2gd(ERFA_WGS84).
inline constexpr double wgs84_a = 6378137.0;
inline constexpr double wgs84_f = 1.0 / 298.257223563;

// Geodetic height (m) of an Earth-fixed position, by Bowring's (1976) single
// step from the parametric latitude, then the height from that latitude in
// the form that is insensitive to its error (h = p cos phi + z sin phi -
// a sqrt(1 - e^2 sin^2 phi): a latitude error d changes h by O(r d^2)). Three
// square roots, no trigonometric call. Agrees with eraGc2gd within 1 m (SPEC)
// from 0 to 40,000 km: tests/test_geodetic_height.cpp measures it (far
// better, see there). At the centre (r = 0) it returns -b.
double geodetic_height(const Eigen::Vector3d& r_itrs) noexcept;

}  // namespace swarmprop::detail
