// Impacts inside a step (kernels/impact_events.hpp): a lane whose trajectory
// meets the Earth's surface between two step ends stops with status impact at
// its last good state, and its event_time is the crossing, refined inside the
// step. The reference fall times come from an independent integration of the
// two-body motion in long double with a fine fixed step (not from the conic
// formulas of src/surface_crossing.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "options_for.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double mu = constants::mu_earth;
constexpr double radius = constants::earth_mean_radius;

// Time at which the planar two-body motion from (r0, 0) with velocity
// (0, vt) first reaches |r| = radius: RK4 in long double at 1 ms steps, the
// crossing found by Hermite-cubic interpolation of |r|^2 within the last step
// (error ~1e-9 s).
double reference_fall_time(double r0, double vt) {
    using ld = long double;
    struct s4 {
        ld x, y, vx, vy;
    };
    const auto f = [](const s4& s) {
        const ld r2 = s.x * s.x + s.y * s.y;
        const ld k = -ld(mu) / (r2 * std::sqrt(r2));
        return s4{s.vx, s.vy, k * s.x, k * s.y};
    };
    const auto add = [](const s4& a, const s4& b, ld c) {
        return s4{a.x + c * b.x, a.y + c * b.y, a.vx + c * b.vx, a.vy + c * b.vy};
    };
    const ld h = 1e-3L;
    s4 s{r0, 0.0L, 0.0L, vt};
    ld t = 0.0L;
    const ld target = ld(radius) * ld(radius);
    for (;;) {
        const s4 k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
        s4 n = s;
        n.x += h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
        n.y += h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y);
        n.vx += h / 6 * (k1.vx + 2 * k2.vx + 2 * k3.vx + k4.vx);
        n.vy += h / 6 * (k1.vy + 2 * k2.vy + 2 * k3.vy + k4.vy);
        const ld g0 = s.x * s.x + s.y * s.y - target, g1 = n.x * n.x + n.y * n.y - target;
        if (g1 <= 0) {
            // g(t) = |r|^2 - R^2 with g' = 2 r.v: cubic Hermite, root by bisection.
            const ld d0 = 2 * (s.x * s.vx + s.y * s.vy) * h, d1 = 2 * (n.x * n.vx + n.y * n.vy) * h;
            ld lo = 0, hi = 1;
            for (int i = 0; i < 80; ++i) {
                const ld u = (lo + hi) / 2, u2 = u * u, u3 = u2 * u;
                const ld g = (2 * u3 - 3 * u2 + 1) * g0 + (u3 - 2 * u2 + u) * d0 + (-2 * u3 + 3 * u2) * g1 +
                             (u3 - u2) * d1;
                (g > 0 ? lo : hi) = u;
            }
            return double(t + h * (lo + hi) / 2);
        }
        s = n;
        t += h;
    }
}

}  // namespace

// The robustness probe's case: released at rest at 7000 km (falls in ~386 s),
// and with tangential speeds of up to 300 m/s, at steps of half a day and a
// day, which ended `ok` some 100-500 km below their start.
TEST_CASE("an impact inside a long step is found, with its time", "[impact]") {
    const double r0 = 7000e3;
    const std::vector<double> speeds = {0.0, 100.0, 300.0};
    swarm_state initial(speeds.size() + 1);
    for (std::size_t i = 0; i < speeds.size(); ++i)
        initial.set_lane(i, Eigen::Vector3d(r0, 0.0, 0.0), Eigen::Vector3d(0.0, speeds[i], 0.0));
    // A neighbour in LEO, which must not notice.
    const cartesian_state leo = to_cartesian({6878e3, 0.001, 0.9, 0.3, 0.5, 0.1}, mu);
    initial.set_lane(speeds.size(), leo.r, leo.v);
    std::vector<double> reference;
    for (const double vt : speeds) reference.push_back(reference_fall_time(r0, vt));
    // The reference integrator against the closed form of the radial fall
    // from rest (a = r0 / 2, e = 1: t = sqrt(a^3 / mu) (pi - E + sin E),
    // cos E = 1 - R / a; Battin 1999, sec. 4.2).
    const double a = 0.5 * r0, fall_e = std::acos(1.0 - radius / a);
    CHECK(reference[0] ==
          Approx(std::sqrt(a * a * a / mu) * (std::acos(-1.0) - fall_e + std::sin(fall_e))).epsilon(1e-11));

    for (const bool third_bodies : {false, true}) {
        for (const method_id m : {method_id::rk4, method_id::sy4, method_id::ls, method_id::rk8}) {
            // (Cowell: the methods accurate at a minute's steps of a fall.)
            const bool accurate_cowell = m == method_id::rk4 || m == method_id::rk8;
            // (Cowell steps of hours do not follow a fall of minutes at all:
            // off is tested at steps that resolve it.)
            for (const stabilise_mode mode :
                 {stabilise_mode::automatic, stabilise_mode::always, stabilise_mode::off}) {
                if (mode == stabilise_mode::off && !accurate_cowell) continue;
                for (const double h : mode == stabilise_mode::off ? std::vector<double>{60.0, 100.0}
                                                                  : std::vector<double>{43200.0, 86400.0}) {
                    const bool exact_start = mode != stabilise_mode::off;
                    swarm_state s = initial;
                    propagator(test::options_for(m, mode, third_bodies)).propagate(s, 100.0, 86400.0, h);
                    for (std::size_t i = 0; i < speeds.size(); ++i) {
                        INFO(method(m).name
                             << ", " << stabilise_mode_name(mode) << ", step " << h << " s, Moon and Sun "
                             << third_bodies << ", tangential speed " << speeds[i] << " m/s: event at "
                             << s.data(component::event_time)[i] - 100.0 << " s, reference " << reference[i]
                             << " s");
                        REQUIRE(s.status(i) == lane_status::impact);
                        // Frozen at its last good state: the start of the step.
                        if (exact_start) {
                            CHECK(s.position(i) == initial.position(i));
                            CHECK(s.velocity(i) == initial.velocity(i));
                        }
                        // The conic of the step start: exact for two bodies
                        // from the start; Moon and Sun move the fall by ~1e-5
                        // s, and Cowell steps reach the last step start with
                        // their own (small) error.
                        CHECK(s.data(component::event_time)[i] - 100.0 ==
                              Approx(reference[i]).margin(third_bodies || !exact_start ? 1e-3 : 1e-6));
                    }
                    INFO("the LEO neighbour, " << method(m).name << ", " << stabilise_mode_name(mode)
                                               << ", step " << h << " s, Moon and Sun " << third_bodies);
                    // (L/s, first order, integrates the deviation from the
                    // conic over ~50 radians of the LEO lane's motion per
                    // half-day step: with Moon and Sun its second step's
                    // conic is off by enough to graze the Earth, and it does.)
                    if (!third_bodies || m != method_id::ls) {
                        CHECK(s.status(speeds.size()) == lane_status::ok);
                        CHECK(std::isinf(s.data(component::event_time)[speeds.size()]));
                    }
                }
            }
        }
    }
}

// A LEO conic whose periapsis lies 5 km below the surface is caught at the
// step that passes it, however long; 5 km above, it is not.
TEST_CASE("a periapsis below the surface inside a step is an impact", "[impact]") {
    for (const double depth : {5e3, -5e3}) {
        const double rp = radius - depth;
        const double ra = radius + 1500e3;
        const double a = 0.5 * (rp + ra), e = (ra - rp) / (ra + rp);
        // At apoapsis: the conic reaches periapsis half an orbit later.
        const cartesian_state start = to_cartesian({a, e, 0.7, 0.2, 0.3, std::acos(-1.0)}, mu);
        const double period = 2.0 * std::acos(-1.0) * std::sqrt(a * a * a / mu);
        for (const double h : {600.0, 0.7 * period, 3.0 * period}) {
            swarm_state s(1);
            s.set_lane(0, start.r, start.v);
            propagator(test::options_for(method_id::rk4, stabilise_mode::always, false))
                .propagate(s, 0.0, 3.0 * period, h);
            INFO("periapsis " << -depth << " m above the surface, step " << h << " s");
            if (depth > 0.0) {
                REQUIRE(s.status(0) == lane_status::impact);
                // The first crossing: just before the first periapsis passage.
                const double t = s.data(component::event_time)[0];
                CHECK(t < 0.5 * period);
                CHECK(t > 0.45 * period);
            } else {
                CHECK(s.status(0) == lane_status::ok);
                CHECK(std::isinf(s.data(component::event_time)[0]));
            }
        }
    }
}

// A lane already inside at the start has its event at the start.
TEST_CASE("a lane inside the Earth at the start has its event there", "[impact]") {
    swarm_state s(2);
    s.set_lane(0, Eigen::Vector3d(6000e3, 0.0, 0.0), Eigen::Vector3d(0.0, 7000.0, 0.0));
    s.set_lane(1, Eigen::Vector3d(7000e3, 0.0, 0.0), Eigen::Vector3d(0.0, 7546.0, 0.0));
    propagator(test::options_for(method_id::rk4, stabilise_mode::automatic, false))
        .propagate(s, 50.0, 600.0, 60.0);
    CHECK(s.status(0) == lane_status::impact);
    CHECK(s.data(component::event_time)[0] == 50.0);
    CHECK(s.status(1) == lane_status::ok);
}
