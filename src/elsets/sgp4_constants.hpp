// The constants SGP4 is defined with: WGS-72 (Rev06 section "Gravitational
// constants": the element sets are fitted with these, so other values would
// give a different, not a better, model).
#pragma once

#include <cmath>
#include <numbers>

namespace swarmprop::detail::wgs72 {

inline constexpr double mu = 398600.8;             // km^3/s^2
inline constexpr double radius_km = 6378.135;      // Earth radius, km
inline constexpr double j2 = 0.001082616;
inline constexpr double j3 = -0.00000253881;
inline constexpr double j4 = -0.00000165597;
inline constexpr double j3oj2 = j3 / j2;
// sqrt(mu) in Earth radii^1.5 per minute: 60 / sqrt(R^3 / mu).
inline const double xke = 60.0 / std::sqrt(radius_km * radius_km * radius_km / mu);
inline const double km_per_s = radius_km * xke / 60.0;  // velocity unit: Earth radii/min -> km/s

inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline constexpr double x2o3 = 2.0 / 3.0;

}  // namespace swarmprop::detail::wgs72
