// The stabilised path's Kepler solve (kernels/kepler_lanes.hpp) at steps of
// any length on every conic: fast hyperbolas whose universal functions grow
// like cosh(sqrt(-alpha) chi) far beyond the root, where Laguerre's update
// alone creeps down one e-folding per iteration, and a random sweep of
// conics and steps. The reference is kepler_propagate (src/kepler.cpp,
// itself checked against Kepler's equation in long double in test_kepler.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "options_for.hpp"
#include "population.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double mu = constants::mu_earth;
constexpr double day = 86400.0;

struct lane_case {
    std::string name;
    cartesian_state state;
};

// Tangential at 7000 km at multiples of the escape speed there (the
// robustness probe's cases: 1.3x failed at 86400 s steps, 1.5x ended
// non-finite, 3x ended `ok` at 1.4e167 m), radially outward, and an inbound
// hyperbola that passes perigee (7000 km) inside the day.
std::vector<lane_case> fast_hyperbolas() {
    const double r0 = 7000e3;
    const double escape = std::sqrt(2.0 * mu / r0);
    std::vector<lane_case> cases;
    for (const double f : {1.01, 1.3, 1.5, 2.0, 3.0, 5.0, 10.0})
        cases.push_back({"tangential " + std::to_string(f) + " x escape",
                         {Eigen::Vector3d(r0, 0.0, 0.0), Eigen::Vector3d(0.0, f * escape, 0.0)}});
    cases.push_back(
        {"radial 3 x escape", {Eigen::Vector3d(0.0, r0, 0.0), Eigen::Vector3d(0.0, 3.0 * escape, 0.0)}});
    const cartesian_state perigee{Eigen::Vector3d(r0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 2.0 * escape)};
    cases.push_back({"inbound 2 x escape, perigee in the day", kepler_propagate(perigee, mu, -3600.0)});
    return cases;
}

}  // namespace

TEST_CASE("stabilised steps of any length follow fast hyperbolas", "[encke]") {
    const std::vector<lane_case> cases = fast_hyperbolas();
    swarm_state initial(cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) initial.set_lane(i, cases[i].state.r, cases[i].state.v);
    for (const method_id m : {method_id::rk4, method_id::rk8, method_id::ls, method_id::sy4}) {
        for (const stabilise_mode mode : {stabilise_mode::automatic, stabilise_mode::always}) {
            for (const double h : {3600.0, 43200.0, day}) {
                swarm_state s = initial;
                propagator(test::options_for(m, mode, false)).propagate(s, 0.0, day, h);
                for (std::size_t i = 0; i < cases.size(); ++i) {
                    const cartesian_state exact = kepler_propagate(cases[i].state, mu, day);
                    const double err = (s.position(i) - exact.r).norm() / exact.r.norm();
                    INFO(cases[i].name << ", " << method(m).name << ", " << stabilise_mode_name(mode)
                                       << ", step " << h << " s: relative error " << err
                                       << ", stabilised steps " << s.data(component::stabilised_steps)[i]);
                    REQUIRE(s.status(i) == lane_status::ok);
                    // Automatic mode integrates the slow far legs (under 1e-3
                    // of the local rate per step) by Cowell: only the lanes
                    // stabilised at every step are Kepler-exact.
                    if (s.data(component::stabilised_steps)[i] == std::ceil(day / h)) CHECK(err < 1e-12);
                }
            }
        }
    }
}

// Random conics whose periapsis lies above the surface (so that no lane
// meets it), one stabilised step each of 1 s to 30 days: every lane's solve
// converges (none is marked non-finite) to the Kepler state.
TEST_CASE("one stabilised step of any length on random conics is the Kepler state", "[encke]") {
    test::splitmix64 rng{2026};
    const std::size_t n = 4000;
    swarm_state s(n);
    std::vector<cartesian_state> start(n);
    std::vector<double> dt(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (;;) {
            const double r = std::exp(rng.uniform(std::log(6600e3), std::log(1e9)));
            const double speed = rng.uniform(0.0, 4.0) * std::sqrt(2.0 * mu / r);
            const double theta = std::acos(rng.uniform(-1.0, 1.0));  // velocity's angle to r
            const Eigen::Vector3d rv(r, 0.0, 0.0);
            const Eigen::Vector3d vv(speed * std::cos(theta), speed * std::sin(theta), 0.0);
            const double p = rv.cross(vv).squaredNorm() / mu;
            const double alpha = 2.0 / r - speed * speed / mu;
            const double e = std::sqrt(std::max(0.0, 1.0 - p * alpha));
            if (p / (1.0 + e) > constants::earth_mean_radius + 10e3) {
                start[i] = {rv, vv};
                break;
            }
        }
        dt[i] = std::exp(rng.uniform(0.0, std::log(30.0 * day)));
    }
    // One step per lane: lanes of one step length at a time, in batches of 50.
    const propagator engine(test::options_for(method_id::rk4, stabilise_mode::always, false));
    std::size_t checked = 0;
    for (std::size_t first = 0; first < n; first += 50) {
        swarm_state batch(50);
        for (std::size_t k = 0; k < 50; ++k) batch.set_lane(k, start[first + k].r, start[first + k].v);
        // Every lane of the batch takes the batch's first lane's step...
        const double h = dt[first];
        engine.step(batch, 0.0, h);
        for (std::size_t k = 0; k < 50; ++k) {
            const cartesian_state exact = kepler_propagate(start[first + k], mu, h);
            const double err = (batch.position(k) - exact.r).norm() / exact.r.norm();
            INFO("r0 = " << start[first + k].r.transpose() << " m, v0 = " << start[first + k].v.transpose()
                         << " m/s, step " << h << " s: relative error " << err);
            REQUIRE(batch.status(k) == lane_status::ok);
            CHECK(err < 1e-11);
            ++checked;
        }
    }
    CHECK(checked == n);
}
