// Measured order of every method for the coupled orbit-attitude system
// (technote eq. 10): an eccentric orbit, a tumbling asymmetric body under the
// gravity-gradient torque (which needs the right stage positions), a constant
// torque tau0 and damping. Reference: RK8 with many more steps (its own order
// is measured on the free top in test_attitude_torque_free.cpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "attitude_cases.hpp"
#include "convergence.hpp"

using namespace swarmprop;

namespace {

const kepler_elements orbit{12000e3, 0.3, 0.9, 0.4, 1.2, 0.5};

rigid_body_state tumbling_body() {
    const double n = 2.0 * std::numbers::pi / test::orbit_period(orbit.a);
    rigid_body_state b;
    b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, 1.0, -0.4).normalized()));
    b.inertia = {30.0, 45.0, 60.0};
    b.angular_velocity = {2.0 * n, -1.5 * n, 3.0 * n};
    b.torque = {2e-5, -1e-5, 3e-5};  // N m: comparable to the gravity-gradient torque
    b.damping = 3e-3;                // N m s: e-folds omega in ~1e4 s
    return b;
}

struct run_result {
    rigid_body_state body;
    bool ok;
};

run_result coupled_run(method_id m, double duration, int steps) {
    swarm_state s = test::one_body(orbit, tumbling_body());
    propagator(test::attitude_options(m, true)).propagate(s, 0.0, duration, duration / steps);
    return {s.attitude(0), s.status(0) == lane_status::ok};
}

// The rotational order: the nominal one, except Q (3 instead of 4; see
// kernels/attitude_polynomial.hpp: 3 evaluations cannot give more for a
// first-order system whose acceleration depends on omega).
int rotational_order(const method_info& m) { return m.id == method_id::q ? 3 : m.order; }

}  // namespace

TEST_CASE("every method advances the coupled orbit-attitude system with its order",
          "[attitude][convergence][slow]") {
    const double duration = 0.83 * test::orbit_period(orbit.a);
    const run_result ref = coupled_run(method_id::rk8, duration, 1 << 13);
    REQUIRE(ref.ok);
    // A coarse run of a low-order method may crash into the Earth: an error
    // of 10 then (never one of the three points the order is fitted to,
    // which must be below 1e-3).
    auto error_of = [&](method_id m, int n) {
        const run_result r = coupled_run(m, duration, n);
        return r.ok ? test::attitude_error(r.body, ref.body) : 10.0;
    };
    for (const method_info& m : method_registry()) {
        DYNAMIC_SECTION(m.name) {
            // Rounding floor ~1e-13 here (measured). Euler's large error
            // constant needs up to 2^19 steps to get below 1e-3.
            const int max_steps = m.order == 1 ? 1 << 19 : 1 << 17;
            const double p = test::measured_order([&](int n) { return error_of(m.id, n); },
                                                  [](int n) { return std::max(3e-12, 1e-16 * n); }, 16, max_steps);
            INFO(m.name << ": measured order " << p << ", expected " << rotational_order(m));
            CHECK(std::abs(p - rotational_order(m)) < 0.3);
        }
    }
}

TEST_CASE("the gravity-gradient torque acts, and --gravity-gradient off removes it", "[attitude]") {
    const double duration = 0.5 * test::orbit_period(orbit.a);
    rigid_body_state body = tumbling_body();
    body.torque.setZero();
    body.damping = 0.0;
    swarm_state on = test::one_body(orbit, body), off = on;
    propagator(test::attitude_options(method_id::rk4, true)).propagate(on, 0.0, duration, 10.0);
    propagator(test::attitude_options(method_id::rk4, false)).propagate(off, 0.0, duration, 10.0);
    // Torque-free: |L| conserved; with the torque it changes at the 1e-2 level.
    const double l0 = test::inertial_angular_momentum(body).norm();
    CHECK(std::abs(test::inertial_angular_momentum(off.attitude(0)).norm() - l0) / l0 < 1e-9);
    CHECK(std::abs(test::inertial_angular_momentum(on.attitude(0)).norm() - l0) / l0 > 1e-3);
    // The orbit is the same bits either way: the torque does not act back.
    CHECK(on.position(0) == off.position(0));
    CHECK(on.velocity(0) == off.velocity(0));
}
