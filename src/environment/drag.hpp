// Atmospheric drag on one object (SPEC section 8), internal; header-only and
// inline: three lines the kernels will restate per lane.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "environment/earth_orientation.hpp"

namespace swarmprop::detail {

// The velocity of the object relative to the air, which co-rotates with the
// Earth: v_rel = v - omega_E p x r (GCRS; p the Earth's pole in GCRS).
inline Eigen::Vector3d air_relative_velocity(const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                                             const Eigen::Vector3d& pole) noexcept {
    return v - earth_rotation_rate * pole.cross(r);
}

// a = -(1/2) rho B |v_rel| v_rel, B = cd_area_mass = C_D A / m (m^2/kg),
// rho in kg/m^3 at the object's geodetic height.
inline Eigen::Vector3d drag_acceleration(double rho, double cd_area_mass, const Eigen::Vector3d& r,
                                         const Eigen::Vector3d& v, const Eigen::Vector3d& pole) noexcept {
    const Eigen::Vector3d v_rel = air_relative_velocity(r, v, pole);
    return (-0.5 * rho * cd_area_mass * v_rel.norm()) * v_rel;
}

}  // namespace swarmprop::detail
