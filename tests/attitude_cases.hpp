// One rigid body on an orbit, for the attitude tests (internal to the tests).
#pragma once

#include <cmath>
#include <numbers>

#include "population.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop::test {

// A two-body, one-thread propagator of `m`; gravity gradient as asked.
inline propagator_options attitude_options(method_id m, bool gravity_gradient) {
    propagator_options opt;
    opt.method = m;
    opt.forces.moon = opt.forces.sun = false;
    opt.threads = 1;
    opt.gravity_gradient = gravity_gradient;
    return opt;
}

inline swarm_state one_body(const kepler_elements& el, const rigid_body_state& body) {
    swarm_state s(1);
    const cartesian_state c = to_cartesian(el, constants::mu_earth);
    s.set_lane(0, c.r, c.v);
    s.set_attitude(0, body);
    return s;
}

inline double orbit_period(double a) {
    return 2.0 * std::numbers::pi * std::sqrt(a * a * a / constants::mu_earth);
}

// Rotation angle between two orientations (rad): 2 asin |vec(a* b)|.
inline double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Quaterniond d = a.conjugate() * b;
    return 2.0 * std::asin(std::min(1.0, d.vec().norm()));
}

// Orientation error (rad) plus the relative angular-velocity error.
inline double attitude_error(const rigid_body_state& a, const rigid_body_state& ref) {
    return angle_between(a.orientation, ref.orientation) +
           (a.angular_velocity - ref.angular_velocity).norm() / ref.angular_velocity.norm();
}

// Rotational kinetic energy and the inertial angular momentum R(q) I omega.
inline double kinetic_energy(const rigid_body_state& b) {
    return 0.5 * b.inertia.dot(b.angular_velocity.cwiseProduct(b.angular_velocity));
}
inline Eigen::Vector3d inertial_angular_momentum(const rigid_body_state& b) {
    return b.orientation.normalized() * b.inertia.cwiseProduct(b.angular_velocity);
}

}  // namespace swarmprop::test

namespace swarmprop::test {

// Gives every lane i with i % 3 != 1 a reproducible tumbling rigid body (some
// with tau0 and damping); lanes i % 3 == 1 stay without attitude.
inline void add_bodies(swarm_state& s, std::uint64_t seed = 7) {
    splitmix64 rng{seed};
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i % 3 == 1) continue;
        rigid_body_state b;
        b.orientation = Eigen::Quaterniond(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                                           rng.uniform(-1, 1))
                            .normalized();
        const double i1 = rng.uniform(10, 100), i2 = rng.uniform(10, 100);
        b.inertia = {i1, i2, rng.uniform(std::abs(i1 - i2), i1 + i2)};
        b.angular_velocity = {rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)};
        if (i % 4 == 0) {
            b.torque = {rng.uniform(-1e-4, 1e-4), rng.uniform(-1e-4, 1e-4), rng.uniform(-1e-4, 1e-4)};
            b.damping = rng.uniform(0.0, 0.1);
        }
        s.set_attitude(i, b);
    }
}

}  // namespace swarmprop::test
