// Attitude lanes among plain lanes: per-lane independence, plain lanes that
// pay nothing and give the bits of a state without attitude, failing attitude
// lanes that stay alone (also when they fail inside a block), validation
// before any lane is touched, ISAs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "attitude_cases.hpp"
#include "population.hpp"

using namespace swarmprop;

namespace {

propagator_options options(method_id m, unsigned threads = 1, std::size_t tile = 1024) {
    propagator_options opt;
    opt.method = m;
    opt.threads = threads;
    opt.tile_lanes = tile;
    return opt;
}

bool same_bits(const double* a, const double* b) { return std::memcmp(a, b, sizeof(double)) == 0; }

// Translational state, status and (when both have it) attitude are the same bits.
bool same_lane(const swarm_state& a, std::size_t i, const swarm_state& b, std::size_t j) {
    for (int c = 0; c < component_count; ++c) {
        const auto comp = static_cast<component>(c);
        if (!same_bits(a.data(comp) + i, b.data(comp) + j)) return false;
    }
    if (a.status(i) != b.status(j) || a.has_attitude(i) != b.has_attitude(j)) return false;
    if (!a.has_attitude(i)) return true;
    for (int c = 0; c < attitude_component_count; ++c) {
        const auto comp = static_cast<attitude_component>(c);
        if (!same_bits(a.data(comp) + i, b.data(comp) + j)) return false;
    }
    return true;
}

swarm_state lane_alone(const swarm_state& s, std::size_t i) {
    swarm_state one(1);
    one.set_lane(0, s.position(i), s.velocity(i));
    one.set_extra_acceleration(0, s.extra_acceleration(i));
    if (s.has_attitude(i)) {
        one.enable_attitude();  // raw copy: set_attitude would renormalise q
        for (int c = 0; c < attitude_component_count; ++c) {
            const auto comp = static_cast<attitude_component>(c);
            one.data(comp)[0] = s.data(comp)[i];
        }
    }
    return one;
}

}  // namespace

TEST_CASE("an attitude lane beside plain lanes gives the bits it gives alone", "[attitude][reproducible]") {
    for (const method_id m : {method_id::rk4, method_id::ld, method_id::q, method_id::sy4}) {
        DYNAMIC_SECTION(method(m).name) {
            swarm_state mixed = test::mixed_population(29);
            test::add_bodies(mixed);
            const swarm_state init = mixed;
            const propagator prop(options(m));
            prop.propagate(mixed, 0.0, 3600.0, 30.0);
            for (std::size_t i = 0; i < init.size(); ++i) {
                swarm_state alone = lane_alone(init, i);
                prop.propagate(alone, 0.0, 3600.0, 30.0);
                REQUIRE(same_lane(mixed, i, alone, 0));
                REQUIRE(mixed.status(i) == lane_status::ok);
            }
            // Plain lanes: the same bits as in a state with no attitude arrays at all.
            swarm_state plain = test::mixed_population(29);
            REQUIRE_FALSE(plain.has_attitude_arrays());
            prop.propagate(plain, 0.0, 3600.0, 30.0);
            for (std::size_t i = 1; i < init.size(); i += 3) REQUIRE(same_lane(mixed, i, plain, i));
            // Threads and tile size change nothing either.
            swarm_state split = init;
            propagator(options(m, 2, 8)).propagate(split, 0.0, 3600.0, 30.0);
            for (std::size_t i = 0; i < init.size(); ++i) REQUIRE(same_lane(mixed, i, split, i));
        }
    }
}

TEST_CASE("a state without attitude lanes allocates no attitude arrays", "[attitude]") {
    swarm_state s = test::mixed_population(16);
    const std::size_t plain_bytes = s.bytes();
    CHECK_FALSE(s.has_attitude_arrays());
    CHECK_FALSE(s.has_attitude(3));
    s.set_attitude(3, [] {
        rigid_body_state b;
        b.inertia = {1.0, 2.0, 2.5};
        return b;
    }());
    CHECK(s.has_attitude_arrays());
    CHECK(s.has_attitude(3));
    CHECK_FALSE(s.has_attitude(4));
    CHECK(s.bytes() == plain_bytes + s.padded_size() * sizeof(double) * attitude_component_count);
    // Copies and resizes keep it; clear_attitude takes it away.
    swarm_state copy = s;
    CHECK(copy.has_attitude(3));
    copy.resize(40);
    CHECK(copy.has_attitude(3));
    CHECK_FALSE(copy.has_attitude(39));
    CHECK(copy.attitude(39).orientation.w() == 1.0);
    copy.clear_attitude(3);
    CHECK_FALSE(copy.has_attitude(3));
}

TEST_CASE("set_attitude refuses what is not a rigid body, naming the value", "[attitude][validation]") {
    swarm_state s(4);
    rigid_body_state b;
    b.inertia = {1.0, 2.0, 2.5};
    b.orientation = Eigen::Quaterniond(1.0 + 2e-7, 0.0, 0.0, 0.0);  // within 1e-6: normalised
    s.set_attitude(1, b);
    CHECK(s.attitude(1).orientation.w() == 1.0);
    b.orientation = Eigen::Quaterniond(1.01, 0.0, 0.0, 0.0);
    CHECK_THROWS_WITH(s.set_attitude(1, b), Catch::Contains("lane 1") && Catch::Contains("norm 1.01") &&
                                                Catch::Contains("1e-6"));
    b.orientation = Eigen::Quaterniond::Identity();
    b.inertia = {1.0, -2.0, 2.5};
    CHECK_THROWS_WITH(s.set_attitude(2, b), Catch::Contains("I2") && Catch::Contains("not positive"));
    b.inertia = {1.0, 2.0, 3.5};
    CHECK_THROWS_WITH(s.set_attitude(2, b), Catch::Contains("I3") && Catch::Contains("triangle"));
    b.inertia = {1.0, 2.0, 2.5};
    b.angular_velocity = {0.0, std::numeric_limits<double>::infinity(), 0.0};
    CHECK_THROWS_WITH(s.set_attitude(2, b), Catch::Contains("wy") && Catch::Contains("not finite"));
    b.angular_velocity.setZero();
    b.damping = -1.0;
    CHECK_THROWS_WITH(s.set_attitude(2, b), Catch::Contains("damping") && Catch::Contains("negative"));
    CHECK_FALSE(s.has_attitude(2));
}

TEST_CASE("a failing attitude lane gets nonfinite and its neighbours keep their bits", "[attitude][status]") {
    swarm_state init = test::mixed_population(12);
    test::add_bodies(init);
    swarm_state clean = init;
    const propagator prop(options(method_id::rk4));
    prop.propagate(clean, 0.0, 600.0, 10.0);

    swarm_state dirty = init;
    // Lane 3: NaN angular velocity from the start. Lane 5: so fast that the
    // first step overflows (finite input, non-finite result).
    dirty.data(attitude_component::wx)[3] = std::numeric_limits<double>::quiet_NaN();
    dirty.data(attitude_component::wx)[5] = 1e160;
    dirty.data(attitude_component::wy)[5] = 1e160;
    const auto summary = prop.propagate(dirty, 0.0, 600.0, 10.0);
    CHECK(summary.lanes_failed == 2);
    CHECK(dirty.status(3) == lane_status::nonfinite);
    CHECK(dirty.status(5) == lane_status::nonfinite);
    // Frozen at the input (the failing step is not taken).
    CHECK(dirty.data(attitude_component::wx)[5] == 1e160);
    CHECK(dirty.position(5) == init.position(5));
    for (std::size_t i = 0; i < init.size(); ++i) {
        if (i == 3 || i == 5) continue;
        REQUIRE(same_lane(clean, i, dirty, i));
    }
}

TEST_CASE("the propagator refuses an invalid attitude before touching any lane", "[attitude][validation]") {
    swarm_state s = test::mixed_population(6);
    test::add_bodies(s);
    s.data(attitude_component::I3)[2] = 1e4;  // breaks the triangle inequality
    const swarm_state before = s;
    const propagator prop(options(method_id::rk4));
    CHECK_THROWS_WITH(prop.propagate(s, 0.0, 60.0, 10.0),
                      Catch::Contains("propagate: lane 2: I3") && Catch::Contains("triangle"));
    s.data(attitude_component::I3)[2] = before.data(attitude_component::I3)[2];
    s.data(attitude_component::qw)[0] *= 2.0;
    CHECK_THROWS_WITH(prop.step(s, 0.0, 10.0), Catch::Contains("step: lane 0: qw,qx,qy,qz"));
    s.data(attitude_component::qw)[0] = before.data(attitude_component::qw)[0];
    for (std::size_t i = 0; i < s.size(); ++i) REQUIRE(same_lane(s, i, before, i));
}

TEST_CASE("attitude lanes agree across ISAs: bit for bit with FMA, within rounding on sse2", "[attitude][isa]") {
    for (const method_id m : {method_id::rk8, method_id::q, method_id::sy6}) {
        swarm_state init = test::mixed_population(37);
        test::add_bodies(init);
        propagator_options opt = options(m);
        opt.kernel_isa = isa::scalar;
        swarm_state ref = init;
        propagator(opt).propagate(ref, 0.0, 1800.0, 20.0);
        for (const isa which : supported_isas()) {
            if (which == isa::scalar) continue;
            DYNAMIC_SECTION(method(m).name << " " << isa_name(which)) {
                opt.kernel_isa = which;
                swarm_state got = init;
                propagator(opt).propagate(got, 0.0, 1800.0, 20.0);
                for (std::size_t i = 0; i < init.size(); ++i) {
                    if (which != isa::sse2) {
                        REQUIRE(same_lane(ref, i, got, i));
                    } else if (init.has_attitude(i)) {
                        CHECK(test::attitude_error(got.attitude(i), ref.attitude(i)) < 1e-11);
                    }
                }
            }
        }
    }
}

namespace {

// Attitude lanes failing inside a block, among lanes with and without attitude.
enum class attitude_failure { falls_in, spins_up, plain_falls_in };

swarm_state attitude_population_with(const std::vector<attitude_failure>& failing) {
    swarm_state s = test::mixed_population(21);
    test::add_bodies(s);  // every lane but 1, 4, 7, ...
    for (const attitude_failure f : failing) {
        switch (f) {
            case attitude_failure::falls_in:  // lane 5 (attitude): into the Earth about ten steps in
                s.set_lane(5, Eigen::Vector3d(constants::earth_mean_radius + 100e3, 0.0, 0.0),
                           Eigen::Vector3d(-200.0, 0.0, 0.0));
                break;
            case attitude_failure::spins_up: {
                // Lane 8: a sphere (no Euler coupling, a gravity-gradient torque
                // of rounding size) without damping and with a body torque of
                // 1e6 N m spins up by 2e4 rad/s per second about x, until a
                // rotation of one stage or substep exceeds the range of the
                // rotations' sine (half angles up to 2^23 rad,
                // kernels/lane_trig.hpp): at omega ~ 1.6e6 (RK, Q: ~8 steps in) to
                // ~2.5e6 rad/s (SY4's longest substep, 1.35 h: ~12 steps in). Its
                // orbit stays healthy.
                rigid_body_state b = s.attitude(8);
                b.inertia = {50.0, 50.0, 50.0};
                b.angular_velocity = {0.01, 0.0, 0.0};
                b.torque = {1e6, 0.0, 0.0};
                b.damping = 0.0;
                s.set_attitude(8, b);
                break;
            }
            case attitude_failure::plain_falls_in:  // lane 4 (no attitude), in lane 5's batch
                s.set_lane(4, Eigen::Vector3d(0.0, constants::earth_mean_radius + 50e3, 0.0),
                           Eigen::Vector3d(0.0, -150.0, 7000.0));
                break;
        }
    }
    return s;
}

}  // namespace

TEST_CASE("attitude lanes failing inside a block end as if checked after every step", "[attitude][status]") {
    // The attitude kernels, too, check a block's lanes once at its end (orbit
    // and q, omega) and replay a tile with a failed lane with the per-step
    // check (kernels/tile_runner.hpp, lane_checks); a call of one step is the per-step
    // reference. Lanes without attitude and frozen lanes in an attitude batch
    // compute on with stand-ins and must store what they had.
    using F = attitude_failure;
    const std::vector<std::vector<F>> cases = {
        {F::falls_in}, {F::spins_up}, {F::plain_falls_in}, {F::falls_in, F::spins_up, F::plain_falls_in}};
    for (const stabilise_mode mode : {stabilise_mode::off, stabilise_mode::automatic})
    for (const bool third_bodies : {false, true})
    for (const method_id m : {method_id::rk4, method_id::rk8, method_id::q, method_id::sy4})
    for (const auto& failing : cases) {
        INFO("method " << method(m).name << ", third bodies " << third_bodies << ", stabilise "
                       << stabilise_mode_name(mode) << ", failing lanes " << failing.size() << ", first kind "
                       << int(failing[0]));
        const swarm_state init = attitude_population_with(failing);
        const auto run = test::blocks_match_steps(options(m), mode, third_bodies, init, failing.size(), same_lane);
        const swarm_state& blocks = run.blocks;
        // Lanes without attitude computed on with stand-ins: their (unused)
        // attitude arrays must hold what they held (same_lane skips them).
        for (std::size_t i = 0; i < init.size(); ++i)
            if (!init.has_attitude(i))
                for (int c = 0; c < attitude_component_count; ++c) {
                    const auto comp = static_cast<attitude_component>(c);
                    REQUIRE(same_bits(blocks.data(comp) + i, init.data(comp) + i));
                    REQUIRE(same_bits(run.stepped.data(comp) + i, init.data(comp) + i));
                }
        for (const F f : failing) {
            switch (f) {
                case F::falls_in: CHECK(blocks.status(5) == lane_status::impact); break;
                case F::plain_falls_in: CHECK(blocks.status(4) == lane_status::impact); break;
                case F::spins_up: {
                    CHECK(blocks.status(8) == lane_status::nonfinite);
                    // Frozen at its last good state, some steps in: spun up, finite.
                    const double w = blocks.data(attitude_component::wx)[8];
                    INFO("omega_x " << w);
                    CHECK(std::isfinite(w));
                    CHECK(w > 5e5);  // some steps taken
                    CHECK(w < 2.6e6);  // but stopped where the range ends
                    const auto q = blocks.attitude(8).orientation;
                    CHECK(std::fabs(q.norm() - 1.0) < 1e-12);  // and still a rotation
                    break;
                }
            }
        }
    }
}
