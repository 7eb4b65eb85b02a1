// The gravity-gradient torque on a circular orbit: small pitch librations
// about the Earth-pointing equilibrium against linear theory, and the
// symplectic methods' bounded energy over long runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "attitude_cases.hpp"

using namespace swarmprop;

namespace {

constexpr double radius = 7000e3;
const kepler_elements circular{radius, 0.0, 0.0, 0.0, 0.0, 0.0};  // r0 = (a,0,0), v0 along +y, normal +z

double mean_motion() { return std::sqrt(constants::mu_earth / (radius * radius * radius)); }

// Earth-pointing attitude at t = 0: body axis 1 along track (+y), axis 2 the
// orbit normal (+z), axis 3 radial (+x); turning with the orbit, omega = (0, n, 0).
rigid_body_state earth_pointing(const Eigen::Vector3d& inertia, double pitch) {
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d::UnitY();
    axes.col(1) = Eigen::Vector3d::UnitZ();
    axes.col(2) = Eigen::Vector3d::UnitX();
    rigid_body_state b;
    b.orientation = Eigen::Quaterniond(axes) * Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    b.inertia = inertia;
    b.angular_velocity = {0.0, mean_motion(), 0.0};
    return b;
}

}  // namespace

// Linearised pitch equation about the equilibrium (e.g. Hughes, Spacecraft
// Attitude Dynamics, ch. 9): I_y theta'' + 3 n^2 (I_x - I_z) theta = 0 with x
// along track, y the orbit normal, z radial, so omega_p = n sqrt(3 (I_x - I_z) / I_y).
TEST_CASE("small pitch librations have the period of linear theory", "[attitude][gravity-gradient]") {
    const Eigen::Vector3d inertia(100.0, 120.0, 40.0);  // I_x, I_y (pitch), I_z (radial, smallest)
    const double n = mean_motion();
    const double omega_p = n * std::sqrt(3.0 * (inertia[0] - inertia[2]) / inertia[1]);
    const double period = 2.0 * std::numbers::pi / omega_p;

    for (const method_id m : {method_id::rk4, method_id::q, method_id::sy4}) {
        DYNAMIC_SECTION(method(m).name) {
            swarm_state s = test::one_body(circular, earth_pointing(inertia, 0.01));
            const propagator prop(test::attitude_options(m, true));
            // The pitch rate omega_2 - n = theta' ~ -sin(omega_p t): zero every half period.
            const double h = 10.0;
            std::vector<double> crossings;
            double t = 0.0, prev = 0.0;
            while (crossings.size() < 7 && t < 5.0 * period) {
                prop.step(s, t, h);
                t += h;
                const double rate = s.attitude(0).angular_velocity[1] - n;
                if (t > h && (rate < 0.0) != (prev < 0.0)) crossings.push_back(t - h * rate / (rate - prev));
                prev = rate;
            }
            REQUIRE(crossings.size() == 7);
            const double measured = (crossings[6] - crossings[0]) / 3.0;
            INFO("linear theory " << period << " s, measured " << measured << " s");
            CHECK(std::abs(measured - period) / period < 5e-3);
            // The body stays Earth-pointing: roll and yaw rates stay ~0.
            CHECK(std::abs(s.attitude(0).angular_velocity[0]) < 1e-12);
            CHECK(std::abs(s.attitude(0).angular_velocity[2]) < 1e-12);
        }
    }
}

// On a circular orbit the rotation has a Jacobi integral: in the frame turning
// with the orbit (rate n about its normal z) the potential does not depend on
// time, so J = T + U - n z.(R I omega) is conserved, with the MacCullagh
// potential U = (3 mu / 2 r^3) s.(I s) (s = unit radial vector in body axes;
// its gradient is the torque (3 mu/r^3) s x (I s) used by the kernels).
TEST_CASE("symplectic methods keep the rotational Jacobi integral bounded over long runs",
          "[attitude][gravity-gradient][symplectic]") {
    const Eigen::Vector3d inertia(100.0, 120.0, 40.0);
    const double n = mean_motion();
    // A large planar pitch libration (0.6 rad): regular motion, so an
    // integrator's J error oscillates unless it drifts (3-axis tumbling is
    // chaotic and wanders over the energy surface, which blurs that).
    const rigid_body_state body = earth_pointing(inertia, 0.6);
    auto jacobi = [&](const swarm_state& s) {
        const rigid_body_state b = s.attitude(0);
        const Eigen::Vector3d r = s.position(0);
        const Eigen::Vector3d sb = b.orientation.conjugate() * r.normalized();
        const double rr = r.norm();
        return test::kinetic_energy(b) + 1.5 * constants::mu_earth / (rr * rr * rr) * sb.dot(inertia.cwiseProduct(sb)) -
               n * test::inertial_angular_momentum(b).z();
    };
    const double scale = inertia.maxCoeff() * n * n;  // J's natural size
    const int orbits = 2000;
    const double orbit = 2.0 * std::numbers::pi / n;
    // Largest |J - J0| / scale within each tenth of the run, 128 steps per orbit.
    auto tenths = [&](method_id m) {
        swarm_state s = test::one_body(circular, body);
        const propagator prop(test::attitude_options(m, true));
        const double j0 = jacobi(s);
        std::vector<double> worst(10, 0.0);
        for (int k = 0; k < orbits; ++k) {
            prop.propagate(s, k * orbit, orbit, orbit / 128.0);
            double& w = worst[std::size_t(k * 10 / orbits)];
            w = std::max(w, std::abs(jacobi(s) - j0) / scale);
        }
        REQUIRE(s.status(0) == lane_status::ok);
        return worst;
    };
    // SY4 and SY6: the error oscillates (with the orbit's own small errors)
    // but does not grow. (SY2's orbit is eccentric enough at this step for
    // its apse precession to modulate J by 3x, which says nothing about the
    // rotation.)
    for (const method_id m : {method_id::sy4, method_id::sy6}) {
        const std::vector<double> w = tenths(m);
        INFO(method(m).name << ": |dJ|/scale per tenth, first " << w.front() << ", max "
                            << *std::max_element(w.begin(), w.end()) << ", last " << w.back());
        CHECK(*std::max_element(w.begin(), w.end()) < 3.0 * w.front());
        CHECK(w.back() < 2.0 * w.front());
    }
    // The same measure sees RK4's secular drift: it can fail.
    const std::vector<double> w = tenths(method_id::rk4);
    INFO("rk4: first tenth " << w.front() << ", last tenth " << w.back());
    CHECK(w.back() > 5.0 * w.front());
}
