// The free asymmetric top (gravity gradient off, no tau0): conservation with
// RK8, the measured order of every Runge-Kutta method in q and omega, and the
// intermediate-axis (Dzhanibekov) flip period against the elliptic-integral
// solution.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "attitude_cases.hpp"
#include "convergence.hpp"

using namespace swarmprop;

namespace {

const kepler_elements leo{7000e3, 0.001, 0.5, 0.2, 0.3, 0.0};

rigid_body_state asymmetric_top() {
    rigid_body_state b;
    b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
    b.inertia = {1.0, 2.0, 2.8};
    b.angular_velocity = {0.6, 0.25, -0.7};  // polhode about axis 3, away from the separatrix
    return b;
}

rigid_body_state torque_free_run(method_id m, const rigid_body_state& body, double duration, int steps) {
    swarm_state s = test::one_body(leo, body);
    propagator(test::attitude_options(m, false)).propagate(s, 0.0, duration, duration / steps);
    REQUIRE(s.status(0) == lane_status::ok);
    return s.attitude(0);
}

}  // namespace

TEST_CASE("torque-free RK8 conserves kinetic energy and inertial angular momentum over 1000 rotations",
          "[attitude]") {
    const rigid_body_state body = asymmetric_top();
    const double rotation = 2.0 * std::numbers::pi / body.angular_velocity.norm();
    const double duration = 1000.0 * rotation;
    const rigid_body_state end = torque_free_run(method_id::rk8, body, duration, 100000);
    const double e0 = test::kinetic_energy(body);
    const Eigen::Vector3d l0 = test::inertial_angular_momentum(body);
    const double de = std::abs(test::kinetic_energy(end) - e0) / e0;
    const double dl = (test::inertial_angular_momentum(end) - l0).norm() / l0.norm();
    INFO("relative energy change " << de << ", angular momentum change " << dl);
    CHECK(de < 1e-10);
    CHECK(dl < 1e-10);
    // The body really turned: not a run that left the state alone.
    CHECK(test::angle_between(end.orientation, body.orientation) > 1e-3);
}

TEST_CASE("every Runge-Kutta method reaches its nominal order in q and omega on an asymmetric top",
          "[attitude][convergence][slow]") {
    const rigid_body_state body = asymmetric_top();
    const double duration = 13.7;  // ~1.7 rotations: not a whole number of anything
    const rigid_body_state ref = torque_free_run(method_id::rk8, body, duration, 1 << 14);
    for (const method_info& m : method_registry()) {
        if (m.family != method_family::runge_kutta) continue;
        DYNAMIC_SECTION(m.name) {
            const double p = test::measured_order(
                [&](int n) { return test::attitude_error(torque_free_run(m.id, body, duration, n), ref); },
                // The rounding floor is ~5e-14 here (measured); 60x above it the
                // points are clean.
                [](int n) { return std::max(3e-12, 1e-16 * n); });
            INFO(m.name << ": measured order " << p << ", nominal " << m.order);
            CHECK(std::abs(p - m.order) < 0.3);
        }
    }
}

// Landau & Lifshitz, Mechanics, section 37 (I1 < I2 < I3, L^2 > 2 E I2; swap
// 1 and 3 otherwise): omega_2 ~ sn(tau, k) with
//   tau = t sqrt((I3 - I2)(L^2 - 2 E I1) / (I1 I2 I3)),
//   k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)),
// so omega_2 changes sign every 2 K(k) in tau: flip and flip back take
// T = 4 K(k) / sqrt(...).
TEST_CASE("the intermediate-axis flip period matches the elliptic-integral value", "[attitude]") {
    rigid_body_state body;
    body.inertia = {1.0, 2.0, 3.0};
    body.angular_velocity = {0.02, 1.0, 0.01};  // nearly about the intermediate axis
    const double i1 = body.inertia[0], i2 = body.inertia[1], i3 = body.inertia[2];
    const double e2 = 2.0 * test::kinetic_energy(body);
    const double l2 = body.inertia.cwiseProduct(body.angular_velocity).squaredNorm();
    double a = i1, c = i3;  // the axis the polhode circles is c
    if (l2 < e2 * i2) std::swap(a, c);
    const double rate = std::sqrt((c - i2) * (l2 - e2 * a) / (i1 * i2 * i3));
    const double k2 = (i2 - a) * (e2 * c - l2) / ((c - i2) * (l2 - e2 * a));
    REQUIRE(k2 > 0.0);
    REQUIRE(k2 < 1.0);
    const double period = 4.0 * std::comp_ellint_1(std::sqrt(k2)) / std::abs(rate);

    // Sign changes of omega_2, by linear interpolation between steps.
    const double h = 0.01;
    swarm_state s = test::one_body(leo, body);
    const propagator prop(test::attitude_options(method_id::rk8, false));
    std::vector<double> crossings;
    double t = 0.0, w_prev = body.angular_velocity[1];
    while (crossings.size() < 5 && t < 20.0 * period) {
        prop.step(s, t, h);
        t += h;
        const double w = s.attitude(0).angular_velocity[1];
        if ((w < 0.0) != (w_prev < 0.0)) crossings.push_back(t - h * w / (w - w_prev));
        w_prev = w;
    }
    REQUIRE(crossings.size() == 5);
    // Crossings 0, 2, 4 are one period apart.
    const double measured = 0.5 * (crossings[4] - crossings[0]);
    INFO("analytic period " << period << " s, measured " << measured << " s");
    CHECK(std::abs(measured - period) / period < 1e-3);
    CHECK(std::abs(crossings[2] - crossings[0] - period) / period < 1e-3);
}
