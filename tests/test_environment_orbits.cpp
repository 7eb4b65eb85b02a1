// Drag, radiation pressure and decay in the propagation, end to end (issue 20,
// SPEC section 8): a circular orbit's decay rate against the first-order
// theory, radiation pressure's velocity change in sunlight, a decaying lane's
// status and event time with an unaffected neighbour, lanes with drag never
// stabilised, and the same bits on every ISA with fused multiply-adds.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <vector>

#include "environment/exponential_atmosphere.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double earth_a = 6378137.0;  // WGS84, m
constexpr double omega_earth = 7.292115e-5;

propagator_options drag_options(method_id method) {
    propagator_options opt;
    opt.method = method;
    opt.forces.moon = opt.forces.sun = false;
    opt.threads = 1;
    opt.stabilise = stabilise_mode::off;
    opt.environment.atmosphere = atmosphere_model::exponential;
    return opt;
}

// A circular orbit in the GCRS equator (prograde) of radius r.
void set_equatorial(swarm_state& s, std::size_t lane, double r) {
    s.set_lane(lane, Eigen::Vector3d(r, 0.0, 0.0), Eigen::Vector3d(0.0, std::sqrt(constants::mu_earth / r), 0.0));
}

double semi_major_axis(const swarm_state& s, std::size_t lane) {
    return 1.0 / (2.0 / s.position(lane).norm() - s.velocity(lane).squaredNorm() / constants::mu_earth);
}

}  // namespace

TEST_CASE("drag: a circular orbit decays at the first-order rate", "[environment][drag]") {
    // Gauss's equation for a circular orbit under an along-track drag
    // -(1/2) rho B v_rel^2, v_rel = v - omega_E a (the air co-rotates; the
    // orbit lies in the equator, so v_rel is parallel to v):
    //   da/dt = 2 a^2 v a_t / mu = -rho(h) B sqrt(mu a) (v_rel / v)^2,
    // with h = a - a_WGS84 on the equator. Integrated here with small steps
    // of its own; the propagation's osculating a must follow it.
    const double r0 = earth_a + 400e3, B = 0.01, day = 86400.0;
    swarm_state s(1);
    set_equatorial(s, 0, r0);
    s.set_area_mass(0, B, 0.0);
    const propagator p(drag_options(method_id::rk4));
    p.propagate(s, 0.0, day, 10.0);
    REQUIRE(s.status(0) == lane_status::ok);
    const double da_propagated = semi_major_axis(s, 0) - r0;

    double a = r0;
    const double dt = 1.0;
    auto rate = [&](double x) {
        const double v = std::sqrt(constants::mu_earth / x);
        const double ratio = (v - omega_earth * x) / v;
        return -detail::vallado_atmosphere().density(x - earth_a) * B * std::sqrt(constants::mu_earth * x) *
               ratio * ratio;
    };
    for (double t = 0.0; t < day; t += dt) {
        const double k1 = rate(a), k2 = rate(a + 0.5 * dt * k1), k3 = rate(a + 0.5 * dt * k2),
                     k4 = rate(a + dt * k3);
        a += dt * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    }
    const double da_theory = a - r0;
    INFO("da propagated " << da_propagated << " m, theory " << da_theory << " m");
    REQUIRE(da_theory < -50.0);  // a real decay, not rounding
    CHECK(std::abs(da_propagated - da_theory) <= 0.005 * std::abs(da_theory));
}

TEST_CASE("radiation pressure: the velocity change in sunlight", "[environment][srp]") {
    // An object far from the shadow (on the sunward side of a GEO orbit) for
    // 600 s: SRP is nearly constant, |a| = P (AU/d)^2 C_R A/m, directed away
    // from the Sun; the difference of two runs (C_R A/m = 1 and 0) is a t
    // to the relative size of the gravity gradient over the ~1 m the orbits
    // drift apart (~1e-7).
    propagator_options opt;
    opt.method = method_id::rk4;
    opt.forces.moon = false;
    opt.forces.sun = true;
    opt.threads = 1;
    opt.stabilise = stabilise_mode::off;
    swarm_state with(1), without(1);
    // The Sun at J2000 is near RA 281 deg, Dec -23 deg: start on its side.
    const Eigen::Vector3d sun_dir = Eigen::Vector3d(0.18, -0.90, -0.39).normalized();
    const double r = 4.2164e7;
    const Eigen::Vector3d r0 = r * sun_dir;
    const Eigen::Vector3d v0 = std::sqrt(constants::mu_earth / r) * sun_dir.cross(Eigen::Vector3d::UnitZ()).normalized();
    with.set_lane(0, r0, v0);
    without.set_lane(0, r0, v0);
    with.set_area_mass(0, 0.0, 1.0);
    const propagator p(opt);
    const double T = 600.0;
    p.propagate(with, 0.0, T, 10.0);
    p.propagate(without, 0.0, T, 10.0);
    const Eigen::Vector3d dv = with.velocity(0) - without.velocity(0);
    const double expected = 4.56e-6 * std::pow(constants::astronomical_unit / 1.471e11, 2) * 1.0 * T;
    INFO("|dv| = " << dv.norm() << " m/s, expected about " << expected);
    // (The Sun's distance on 1 January, ~1.471e11 m, is within 0.1% of its
    // distance from the object; the test allows 1%.)
    CHECK(std::abs(dv.norm() - expected) <= 0.01 * expected);
    CHECK(dv.normalized().dot(-sun_dir) > 0.999);
}

TEST_CASE("decay: status decayed, the event inside the step, the neighbour untouched", "[environment][decay]") {
    // Lane 0 starts at 130 km with a large B and comes down to 100 km within
    // the hour; lane 1 is at 700 km without drag.
    auto run = [](double step, bool with_decaying_lane) {
        swarm_state s(2);
        set_equatorial(s, 0, earth_a + 130e3);
        s.set_area_mass(0, 0.05, 0.0);
        set_equatorial(s, 1, earth_a + 700e3);
        if (!with_decaying_lane) s.set_lane(0, Eigen::Vector3d(7.5e6, 0, 0), Eigen::Vector3d(0, 7290.0, 0));
        const propagator p(drag_options(method_id::rk4));
        p.propagate(s, 0.0, 3600.0, step);
        return s;
    };
    const swarm_state a = run(10.0, true), b = run(5.0, true), alone = run(10.0, false);
    REQUIRE(a.status(0) == lane_status::decayed);
    REQUIRE(b.status(0) == lane_status::decayed);
    const double ta = a.values(component::event_time)[0], tb = b.values(component::event_time)[0];
    INFO("decay at " << ta << " s (10 s steps), " << tb << " s (5 s steps)");
    CHECK(ta > 0.0);
    CHECK(ta < 3600.0);
    CHECK(std::abs(ta - tb) <= 1.0);
    // Frozen at the start of the step in which it decayed: still above 100 km.
    CHECK(a.position(0).norm() - earth_a >= 100e3 - 1.0);
    CHECK(a.position(0).norm() - earth_a < 101e3);
    // The neighbour: ok, and the same bits as without the decaying lane.
    CHECK(a.status(1) == lane_status::ok);
    CHECK(std::isinf(a.values(component::event_time)[1]));
    CHECK(a.position(1) == alone.position(1));
    CHECK(a.velocity(1) == alone.velocity(1));
}

TEST_CASE("drag: lanes with drag are never stabilised, their neighbours may be", "[environment][encke]") {
    propagator_options opt = drag_options(method_id::rk4);
    opt.stabilise = stabilise_mode::always;
    swarm_state s(2);
    set_equatorial(s, 0, earth_a + 500e3);
    set_equatorial(s, 1, earth_a + 500e3);
    s.set_area_mass(0, 0.02, 0.0);
    const propagator p(opt);
    p.propagate(s, 0.0, 6000.0, 60.0);
    CHECK(s.values(component::stabilised_steps)[0] == 0.0);
    CHECK(s.values(component::stabilised_steps)[1] == 100.0);
    CHECK(s.status(0) == lane_status::ok);
    CHECK(s.status(1) == lane_status::ok);
    // Drag took energy from lane 0 only.
    CHECK(semi_major_axis(s, 0) < semi_major_axis(s, 1) - 1.0);
}

TEST_CASE("environment: the same bits on every ISA with fused multiply-adds", "[environment][isa]") {
    // Geopotential 8x8, Harris-Priester drag and radiation pressure, Moon and
    // Sun, a mixed population, several method families and both modes.
    const std::size_t n = 40;
    swarm_state initial(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = earth_a + 300e3 + 150e3 * double(i % 7) + (i % 5 == 0 ? 3.5e7 : 0.0);
        const double inc = 0.1 * double(i);
        const Eigen::Vector3d pos(r * std::cos(0.3 * i), r * std::sin(0.3 * i), 0.0);
        const Eigen::Vector3d along(-std::sin(0.3 * i), std::cos(0.3 * i), 0.0);
        const Eigen::Vector3d vel = std::sqrt(constants::mu_earth / r) *
                                    (std::cos(inc) * along + std::sin(inc) * Eigen::Vector3d::UnitZ());
        initial.set_lane(i, pos, vel);
        initial.set_area_mass(i, i % 3 == 0 ? 0.0 : 0.005 * double(i % 4 + 1), i % 4 == 0 ? 0.0 : 0.01 * double(i));
    }
    for (const method_id m : {method_id::rk4, method_id::sy4, method_id::ls, method_id::q, method_id::rk8}) {
        for (const stabilise_mode mode : {stabilise_mode::off, stabilise_mode::automatic}) {
            propagator_options opt;
            opt.method = m;
            opt.threads = 1;
            opt.stabilise = mode;
            opt.environment.geopotential_degree = 8;
            opt.environment.atmosphere = atmosphere_model::harris_priester;
            opt.kernel_isa = isa::scalar;
            swarm_state reference = initial;
            propagator(opt).propagate(reference, 0.0, 7200.0, 120.0);
            for (const isa which : supported_isas()) {
                if (which == isa::scalar || which == isa::sse2 || !isa_built(which)) continue;
                opt.kernel_isa = which;
                swarm_state other = initial;
                propagator(opt).propagate(other, 0.0, 7200.0, 120.0);
                INFO("method " << int(m) << ", mode " << int(mode) << ", isa " << isa_name(which));
                for (const component c : {component::x, component::y, component::z, component::vx, component::vy,
                                          component::vz})
                    CHECK(std::memcmp(other.data(c), reference.data(c), sizeof(double) * n) == 0);
            }
        }
    }
}
