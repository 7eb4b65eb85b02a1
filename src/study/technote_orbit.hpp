// The test orbit of the technote's Section 6 (SPEC section 7) and the
// population of such orbits that the study propagates beside it.
#pragma once

#include <cstddef>

#include "swarmprop/state.hpp"

namespace swarmprop::study {

// The technote's numbers: mean Earth radius 6371.01 km (altitudes are measured
// from it, not from constants::earth_mean_radius), perigee 210.70 km and apogee
// 223.52 km above it, so a = 6588.12 km, e = 12.82 / 13176.24 = 9.73e-4.
inline constexpr double technote_earth_radius = 6371.01e3;  // m
inline constexpr double technote_perigee_altitude = 210.70e3;
inline constexpr double technote_apogee_altitude = 223.52e3;
inline constexpr double technote_sma =
    technote_earth_radius + 0.5 * (technote_perigee_altitude + technote_apogee_altitude);
inline constexpr double technote_eccentricity =
    (technote_apogee_altitude - technote_perigee_altitude) /
    (2.0 * technote_earth_radius + technote_perigee_altitude + technote_apogee_altitude);

// The technote gives neither the epoch nor the orientation. Our choice for
// lane 0 (the "single orbit" of Figures 1 and 2): inclination 51.6 deg (a
// typical crewed LEO), node 0, argument of perigee 0, starting at perigee.
inline constexpr double technote_inclination_deg = 51.6;

// `lanes` orbits of the technote's size and shape: lane 0 as above; lane k >= 1
// with inclination acos(1 - 2 u) (orbit normals spread evenly over the sphere,
// u stratified over (0, 1)), and node, argument of perigee and true anomaly from
// additive recurrences of the golden ratio, sqrt(2) and sqrt(3) (a
// low-discrepancy set: no random numbers, the same population on every
// machine). Throws input_error for lanes == 0.
swarm_state technote_population(std::size_t lanes);

}  // namespace swarmprop::study
