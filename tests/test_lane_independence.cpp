// Results per lane do not depend on threads, tile size, lane order, padding or
// on a neighbour that fails.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include "population.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

propagator_options options(method_id m, unsigned threads, std::size_t tile) {
    propagator_options opt;
    opt.method = m;
    opt.threads = threads;
    opt.tile_lanes = tile;
    return opt;
}

bool same_lane(const swarm_state& a, std::size_t i, const swarm_state& b, std::size_t j) {
    for (int c = 0; c < 6; ++c) {
        const auto comp = static_cast<component>(c);
        if (std::memcmp(a.data(comp) + i, b.data(comp) + j, sizeof(double)) != 0) return false;
    }
    return a.status(i) == b.status(j);
}

}  // namespace

TEST_CASE("threads and tile size do not change any bit", "[reproducible]") {
    for (const method_id m : {method_id::rk4, method_id::rk8, method_id::q, method_id::sy6}) {
        const swarm_state init = test::mixed_population(5000);
        swarm_state a = init, b = init, c = init;
        propagator(options(m, 1, 1024)).propagate(a, 0.0, 3600.0, 30.0);
        propagator(options(m, 2, 64)).propagate(b, 0.0, 3600.0, 30.0);
        propagator(options(m, 2, 8)).propagate(c, 0.0, 3600.0, 30.0);
        for (std::size_t i = 0; i < init.size(); ++i) {
            REQUIRE(same_lane(a, i, b, i));
            REQUIRE(same_lane(a, i, c, i));
        }
    }
}

TEST_CASE("thread_count() is what TBB grants and not what was asked", "[threads]") {
    const std::size_t allowed =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    CHECK(propagator(options(method_id::rk4, 4096, 1024)).thread_count() ==
          std::min<std::size_t>(4096, allowed));
    CHECK(propagator(options(method_id::rk4, 1, 1024)).thread_count() == 1);
    const propagator two(options(method_id::rk4, 2, 1024));
    {
        // A limit set by the application after the propagator was made counts too.
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        CHECK(two.thread_count() == 1);
        CHECK(propagator(options(method_id::rk4, 0, 1024)).thread_count() == 1);
    }
    CHECK(two.thread_count() == std::min<std::size_t>(2, allowed));
}

TEST_CASE("a lane gives the same bits alone, in a batch, or moved to another slot", "[reproducible]") {
    const swarm_state init = test::mixed_population(37);
    swarm_state batch = init;
    const propagator prop(options(method_id::rk6, 1, 1024));
    prop.propagate(batch, 0.0, 7200.0, 45.0);

    // Reversed order: lane i lands in slot n-1-i (another SIMD position).
    swarm_state reversed(init.size());
    for (std::size_t i = 0; i < init.size(); ++i) {
        const std::size_t j = init.size() - 1 - i;
        reversed.set_lane(j, init.position(i), init.velocity(i));
        reversed.set_extra_acceleration(j, init.extra_acceleration(i));
    }
    prop.propagate(reversed, 0.0, 7200.0, 45.0);

    for (std::size_t i = 0; i < init.size(); ++i) {
        swarm_state alone(1);
        alone.set_lane(0, init.position(i), init.velocity(i));
        alone.set_extra_acceleration(0, init.extra_acceleration(i));
        prop.propagate(alone, 0.0, 7200.0, 45.0);
        REQUIRE(same_lane(batch, i, alone, 0));
        REQUIRE(same_lane(batch, i, reversed, init.size() - 1 - i));
    }
}

TEST_CASE("a failing lane is frozen with a status and never poisons its neighbours", "[status]") {
    const swarm_state init = test::mixed_population(16);
    swarm_state clean = init;
    const propagator prop(options(method_id::rk4, 1, 1024));
    prop.propagate(clean, 0.0, 3000.0, 10.0);

    swarm_state dirty = init;
    // Lane 3: non-finite from the start. Lane 5: falls straight down into the Earth.
    dirty.set_position(3, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
    const Eigen::Vector3d r5(constants::earth_mean_radius + 100e3, 0.0, 0.0);
    dirty.set_lane(5, r5, Eigen::Vector3d(-200.0, 0.0, 0.0));
    const auto summary = prop.propagate(dirty, 0.0, 3000.0, 10.0);

    CHECK(summary.lanes_failed == 2);
    CHECK(dirty.status(3) == lane_status::nonfinite);
    CHECK(dirty.status(5) == lane_status::impact);
    // The impacting lane is frozen at its last good state: outside the Earth.
    CHECK(dirty.position(5).norm() >= constants::earth_mean_radius);
    CHECK(dirty.position(5).norm() < r5.norm());
    for (std::size_t i = 0; i < init.size(); ++i) {
        if (i == 3 || i == 5) continue;
        REQUIRE(same_lane(clean, i, dirty, i));
    }
}

namespace {

// A population with lanes that fail inside a block in different ways:
// healthy lanes plus those of `failing` (lane index -> what it does).
enum class failure { falls_in, crosses_chord, overflows, sum_overflows };

swarm_state population_with(const std::vector<failure>& failing) {
    swarm_state s = test::mixed_population(21);
    for (const failure f : failing) {
        switch (f) {
            case failure::falls_in:  // lane 5: into the Earth about ten steps in
                s.set_lane(5, Eigen::Vector3d(constants::earth_mean_radius + 100e3, 0.0, 0.0),
                           Eigen::Vector3d(-200.0, 0.0, 0.0));
                break;
            case failure::crosses_chord:
                // Lane 9: through a 20 km deep chord of the Earth at 20 km/s, inside
                // after the first step, outside again from the sixth: only the
                // smallest |r| of the block shows it.
                s.set_lane(9, Eigen::Vector3d(-600e3, constants::earth_mean_radius - 20e3, 0.0),
                           Eigen::Vector3d(20e3, 0.0, 0.0));
                break;
            case failure::overflows:  // lane 14: |r| ~ a0 t^2 / 2 passes 1.8e308 after ~30 steps
                s.set_extra_acceleration(14, Eigen::Vector3d(4e303, 0.0, 0.0));
                break;
            case failure::sum_overflows:
                // Lane 17: x + y of its position exceeds 1.8e308 from step ~9 to
                // ~46 while both are finite (x rises to ~1.5e308 and falls back; the
                // finiteness check must not read that as non-finite), then x
                // itself overflows at step ~69, in the second block.
                s.set_lane(17, Eigen::Vector3d(0.0, 1e308, 0.0), Eigen::Vector3d(1.1e306, 0.0, 0.0));
                s.set_extra_acceleration(17, Eigen::Vector3d(-4e303, 0.0, 0.0));
                break;
        }
    }
    return s;
}

}  // namespace

TEST_CASE("lanes failing inside a block end as if checked after every step", "[status]") {
    // Without attitude the kernels check a block's lanes once, at its end, and
    // run a tile with a failed lane through the block again with the per-step
    // check (kernels/tile_runner.hpp, lane_checks). A call of one step is a block of one
    // step, so stepping by hand is the per-step reference. Each way of failing
    // is tried alone (so that it alone must trigger the replay) and all together.
    const std::vector<std::vector<failure>> cases = {{failure::falls_in},
                                                     {failure::crosses_chord},
                                                     {failure::overflows},
                                                     {failure::sum_overflows},
                                                     {failure::falls_in, failure::crosses_chord, failure::overflows,
                                                      failure::sum_overflows}};
    for (const stabilise_mode mode : {stabilise_mode::off, stabilise_mode::automatic, stabilise_mode::always})
    for (const bool third_bodies : {false, true})
    for (const method_id m : {method_id::rk4, method_id::rk8, method_id::q, method_id::sy4})
    for (const auto& failing : cases) {
        INFO("method " << method(m).name << ", third bodies " << third_bodies << ", stabilise "
                       << stabilise_mode_name(mode) << ", failing lanes " << failing.size()
                       << ", first kind " << int(failing[0]));
        const swarm_state init = population_with(failing);
        const auto run =
            test::blocks_match_steps(options(m, 1, 1024), mode, third_bodies, init, failing.size(), same_lane);
        const swarm_state& blocks = run.blocks;
        for (const failure f : failing) {
            switch (f) {
                case failure::falls_in: CHECK(blocks.status(5) == lane_status::impact); break;
                case failure::crosses_chord:
                    CHECK(blocks.status(9) == lane_status::impact);
                    CHECK(blocks.position(9) == init.position(9));  // frozen before its first step
                    break;
                case failure::overflows:
                    CHECK(blocks.status(14) == lane_status::nonfinite);
                    CHECK(blocks.position(14).allFinite());
                    // (Stabilised, its deviation overflows Battin's q in the first
                    // step; RK8's stage sums, with coefficients far above 1, overflow
                    // in the first step too.)
                    if (mode == stabilise_mode::off && m != method_id::rk8)
                        CHECK(blocks.position(14) != init.position(14));
                    break;
                case failure::sum_overflows:
                    CHECK(blocks.status(17) == lane_status::nonfinite);
                    if (mode != stabilise_mode::always && m != method_id::rk8)
                        CHECK(blocks.position(17) != init.position(17));
                    break;
            }
        }
    }
}

TEST_CASE("a shortened last step lands exactly on the duration", "[grid]") {
    // 100 s in steps of 30 s = 3 x 30 s + 10 s; the same as stepping by hand.
    const swarm_state init = test::mixed_population(9);
    swarm_state a = init, b = init;
    const propagator prop(options(method_id::rk4, 1, 1024));
    const auto summary = prop.propagate(a, 50.0, 100.0, 30.0);
    CHECK(summary.steps == 4);
    prop.step(b, 50.0, 30.0);
    prop.step(b, 80.0, 30.0);
    prop.step(b, 110.0, 30.0);
    prop.step(b, 140.0, 10.0);
    for (std::size_t i = 0; i < init.size(); ++i) REQUIRE(same_lane(a, i, b, i));
}

TEST_CASE("bad arguments are rejected before any lane is touched", "[validation]") {
    swarm_state s = test::mixed_population(4);
    const swarm_state before = s;
    const propagator prop(options(method_id::rk4, 1, 1024));
    CHECK_THROWS_WITH(prop.propagate(s, 0.0, 100.0, 0.0), Catch::Contains("step 0"));
    CHECK_THROWS_WITH(prop.propagate(s, 0.0, 100.0, -5.0), Catch::Contains("step -5"));
    CHECK_THROWS_WITH(prop.propagate(s, 0.0, -1.0, 5.0), Catch::Contains("duration -1"));
    CHECK_THROWS(prop.step(s, 0.0, std::numeric_limits<double>::infinity()));
    for (std::size_t i = 0; i < s.size(); ++i) REQUIRE(same_lane(s, i, before, i));
}

TEST_CASE("lanes that arrive invalid are marked on load and keep their bits", "[status]") {
    swarm_state s = test::mixed_population(11);
    const Eigen::Vector3d inside(constants::earth_mean_radius - 1.0, 0.0, 0.0);
    s.set_position(2, inside);
    s.set_extra_acceleration(4, Eigen::Vector3d(0.0, std::numeric_limits<double>::infinity(), 0.0));
    s.set_velocity(7, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
    const swarm_state before = s;
    const propagator prop(options(method_id::sy4, 1, 1024));
    CHECK(prop.step(s, 0.0, 20.0).lanes_failed == 3);
    CHECK(s.status(2) == lane_status::impact);
    CHECK(s.status(4) == lane_status::nonfinite);
    CHECK(s.status(7) == lane_status::nonfinite);
    for (const std::size_t i : {2u, 4u, 7u}) {
        CHECK(std::memcmp(s.data(component::x) + i, before.data(component::x) + i, sizeof(double)) == 0);
        CHECK(std::memcmp(s.data(component::vx) + i, before.data(component::vx) + i, sizeof(double)) == 0);
    }
    // Already frozen lanes are not counted again.
    CHECK(prop.step(s, 20.0, 20.0).lanes_failed == 0);
    CHECK(s.status(0) == lane_status::ok);
}

TEST_CASE("a run outside ERFA's 1900-2100 or absurdly long is refused", "[validation]") {
    swarm_state s = test::mixed_population(3);
    propagator_options opt = options(method_id::rk4, 1, 1024);
    set_epoch_iso(opt.forces, "2099-12-31T00:00:00");
    CHECK_THROWS_WITH(propagator(opt).propagate(s, 0.0, 3.0 * 86400.0, 60.0),
                      Catch::Contains("outside 1900-2100"));
    set_epoch_iso(opt.forces, "1850-01-01");
    CHECK_THROWS_WITH(propagator(opt).step(s, 0.0, 60.0), Catch::Contains("outside 1900-2100"));
    opt.forces.moon = opt.forces.sun = false;  // two-body: the epoch plays no role
    CHECK_NOTHROW(propagator(opt).step(s, 0.0, 60.0));
    CHECK_THROWS_WITH(propagator(opt).step(s, 1e300, 60.0), Catch::Contains("1e12"));
}
