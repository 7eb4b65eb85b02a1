#include "environment/solar_radiation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "swarmprop/constants.hpp"

namespace swarmprop::detail {

double shadow_factor(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun) noexcept {
    const Eigen::Vector3d to_sun = r_sun - r;
    const double d = to_sun.norm();
    const double rn = r.norm();
    const double a_s = std::asin(sun_radius / d);
    const double b = std::asin(shadow_earth_radius / rn);
    // Clamped: rounding may take the cosine of parallel vectors past 1.
    const double c = std::acos(std::clamp(-r.dot(to_sun) / (rn * d), -1.0, 1.0));
    if (c >= a_s + b) return 1.0;
    if (c <= b - a_s) return 0.0;
    if (c <= a_s - b) return 1.0 - b * b / (a_s * a_s);
    const double x = (c * c + a_s * a_s - b * b) / (2.0 * c);
    const double y = std::sqrt(std::max(a_s * a_s - x * x, 0.0));
    const double area = a_s * a_s * std::acos(std::clamp(x / a_s, -1.0, 1.0)) +
                        b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
    return 1.0 - area / (std::numbers::pi * a_s * a_s);
}

Eigen::Vector3d srp_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun,
                                 double cr_area_mass) noexcept {
    const double nu = shadow_factor(r, r_sun);
    if (nu == 0.0) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d from_sun = r - r_sun;
    const double d = from_sun.norm();
    const double au_d = constants::astronomical_unit / d;
    return (nu * solar_pressure_1au * au_d * au_d * cr_area_mass / d) * from_sun;
}

}  // namespace swarmprop::detail
