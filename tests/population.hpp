// Reproducible test populations (internal to the tests).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop::test {

// splitmix64: a portable generator, so every machine builds the same population.
struct splitmix64 {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

// A mix of LEO, MEO, eccentric and GEO orbits, all with perigee above 300 km.
inline swarm_state mixed_population(std::size_t n, std::uint64_t seed = 42) {
    splitmix64 rng{seed};
    swarm_state s(n);
    const double two_pi = 2.0 * std::numbers::pi;
    for (std::size_t i = 0; i < n; ++i) {
        const double rp = constants::earth_mean_radius + rng.uniform(300e3, 2000e3);
        const double e = (i % 4 == 3) ? rng.uniform(0.3, 0.75) : rng.uniform(0.0, 0.05);
        const double a = (i % 7 == 6) ? 42164e3 : rp / (1.0 - e);
        const kepler_elements el{a, e, rng.uniform(0.0, std::numbers::pi), rng.uniform(0.0, two_pi),
                                 rng.uniform(0.0, two_pi), rng.uniform(0.0, two_pi)};
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        s.set_lane(i, c.r, c.v);
        if (i % 5 == 0) s.set_extra_acceleration(i, Eigen::Vector3d(1e-6, -2e-6, 3e-7));
    }
    return s;
}

// One object on a two-body orbit: its state, period and a serial propagator
// of `m` for the two-body problem (bodies = earth).
struct two_body_case {
    cartesian_state initial;
    double period;
    swarm_state state;
    propagator_options options;
};

inline two_body_case two_body(const kepler_elements& el, method_id m) {
    two_body_case c{to_cartesian(el, constants::mu_earth),
                    2.0 * std::numbers::pi * std::sqrt(el.a * el.a * el.a / constants::mu_earth),
                    swarm_state(1), propagator_options{}};
    c.state.set_lane(0, c.initial.r, c.initial.v);
    c.options.method = m;
    c.options.forces.moon = c.options.forces.sun = false;
    c.options.threads = 1;
    // These cases test the integrators themselves (Cowell): stabilisation
    // would replace the two-body motion by the analytic orbit.
    c.options.stabilise = stabilise_mode::off;
    return c;
}

// The per-step reference of the block-end check (kernels/tile_runner.hpp, lane_checks):
// `steps` steps of h from t = 0 taken by one propagate() call (blocks of
// many steps) and by one step() call each (blocks of one step, where the
// check at the block's end is the check after every step).
struct blocks_and_steps {
    swarm_state blocks, stepped;
    std::size_t failed_in_blocks = 0, failed_stepping = 0;
};

inline blocks_and_steps propagate_by_blocks_and_by_steps(const propagator& prop, const swarm_state& init,
                                                         int steps, double h) {
    blocks_and_steps r{init, init};
    r.failed_in_blocks = prop.propagate(r.blocks, 0.0, h * steps, h).lanes_failed;
    for (int k = 0; k < steps; ++k) r.failed_stepping += prop.step(r.stepped, h * k, h).lanes_failed;
    return r;
}

// One case of the block-vs-step tests: `opt` with the given stabilisation
// and third bodies, 120 steps of 10 s (two blocks) both ways; both must fail
// `failures` lanes and agree lane by lane (same_lane(a, i, b, j), the test's
// own comparison) and in stabilised_steps.
template <class SameLane>
inline blocks_and_steps blocks_match_steps(propagator_options opt, stabilise_mode mode, bool third_bodies,
                                           const swarm_state& init, std::size_t failures, SameLane same_lane) {
    opt.stabilise = mode;
    opt.forces.moon = opt.forces.sun = third_bodies;
    blocks_and_steps run = propagate_by_blocks_and_by_steps(propagator(opt), init, 120, 10.0);
    CHECK(run.failed_in_blocks == failures);
    CHECK(run.failed_stepping == failures);
    for (std::size_t i = 0; i < init.size(); ++i) {
        REQUIRE(same_lane(run.blocks, i, run.stepped, i));
        REQUIRE(run.blocks.data(component::stabilised_steps)[i] == run.stepped.data(component::stabilised_steps)[i]);
    }
    return run;
}

}  // namespace swarmprop::test
