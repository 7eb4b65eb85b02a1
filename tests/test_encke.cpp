// Orbit stabilisation (Encke's method, kernels/encke.hpp): two-body exactness
// at any step, accuracy with Moon and Sun against a fine Cowell reference,
// per-lane mode decisions, lane independence and ISA agreement.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "body_ephemeris.hpp"
#include "evaluation_times.hpp"
#include "population.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double day = 86400.0;
constexpr double pi = std::numbers::pi;

struct named_orbit {
    const char* name;
    cartesian_state state;
};

// LEO, Molniya (e = 0.74), GEO and a hyperbolic fly-by that passes perigee
// (8,000 km, v_inf ~ 3.3 km/s) during the day.
std::vector<named_orbit> test_orbits() {
    const double mu = constants::mu_earth;
    std::vector<named_orbit> orbits = {
        {"LEO", to_cartesian({6878e3, 0.001, 0.9, 0.3, 0.5, 0.1}, mu)},
        {"Molniya", to_cartesian({26600e3, 0.74, 63.4 * pi / 180, 1.0, 270.0 * pi / 180, 0.2}, mu)},
        {"GEO", to_cartesian({42164e3, 0.0, 0.0, 0.0, 0.0, 1.0}, mu)},
        // a = -mu / v_inf^2 = -36,600 km; e = 1 + rp / |a|; starts 2 h before perigee.
        {"hyperbolic fly-by", cartesian_state{}},
    };
    const double a = -36600e3;
    const double e = 1.0 + 8000e3 / 36600e3;
    const cartesian_state at_perigee = to_cartesian({a, e, 0.5, 2.0, 1.0, 0.0}, mu);
    orbits[3].state = kepler_propagate(at_perigee, mu, -7200.0);
    // Hard cases for the solver: e = 0.99 (perigee 7,000 km), an exactly
    // parabolic state (escape speed at perigee), and a retrograde equatorial
    // circle.
    orbits.push_back({"e = 0.99", to_cartesian({700000e3, 0.99, 0.3, 0.0, 0.0, 0.0}, mu)});
    const double rp = 7000e3;
    orbits.push_back({"parabolic", cartesian_state{Eigen::Vector3d(rp, 0.0, 0.0),
                                                   Eigen::Vector3d(0.0, std::sqrt(2.0 * mu / rp), 0.0)}});
    orbits.push_back({"retrograde equatorial circle", to_cartesian({7000e3, 0.0, pi, 0.0, 0.0, 0.0}, mu)});
    return orbits;
}

swarm_state one_lane(const cartesian_state& s) {
    swarm_state state(1);
    state.set_lane(0, s.r, s.v);
    return state;
}

double position_error(const swarm_state& state, std::size_t lane, const Eigen::Vector3d& r) {
    return (state.position(lane) - r).norm();
}

propagator_options two_body_options(method_id m, stabilise_mode mode) {
    propagator_options o;
    o.method = m;
    o.forces.moon = o.forces.sun = false;
    o.threads = 1;
    o.stabilise = mode;
    return o;
}

}  // namespace

TEST_CASE("stabilised two-body steps of any length give the Kepler result", "[encke]") {
    const double steps[] = {5.0, 60.0, 600.0, 3600.0, 21600.0, day};
    const method_id methods[] = {method_id::rk4, method_id::rk8, method_id::ls, method_id::q, method_id::sy4};
    for (const named_orbit& orbit : test_orbits()) {
        const cartesian_state exact = kepler_propagate(orbit.state, constants::mu_earth, day);
        for (const method_id m : methods) {
            for (const double h : steps) {
                swarm_state state = one_lane(orbit.state);
                propagator(two_body_options(m, stabilise_mode::always)).propagate(state, 0.0, day, h);
                const double err = position_error(state, 0, exact.r);
                INFO(orbit.name << ", " << method(m).name << ", step " << h << " s: " << err << " m");
                REQUIRE(state.status(0) == lane_status::ok);
                CHECK(state.data(component::stabilised_steps)[0] == std::ceil(day / h));
                // "a few millimetres": the chained Kepler solves add ~1e-16
                // relative per step.
                CHECK(err < 3e-3);
            }
        }
    }
}

// The Kepler solve's first update is Halley's for a lane that starts from the
// short-arc guess (|h| sqrt(mu / r0^3) < 0.1) and Laguerre's for the others
// (kernels/kepler_lanes.hpp). At 120 s the test orbits start with both kinds -
// LEO (0.13) beside GEO (0.009), in one batch with AVX-512 or AVX2 - so their
// batch takes both updates (with SSE2's pairs, later in the day near perigee).
TEST_CASE("a batch of Kepler solves from close and from far guesses gives each lane its own bits", "[encke]") {
    const double mu = constants::mu_earth;
    const double h = 120.0;
    const std::vector<named_orbit> orbits = test_orbits();
    swarm_state batch(orbits.size());
    int close = 0;
    for (std::size_t i = 0; i < orbits.size(); ++i) {
        batch.set_lane(i, orbits[i].state.r, orbits[i].state.v);
        const double r0 = orbits[i].state.r.norm();
        if (h * std::sqrt(mu / (r0 * r0 * r0)) < 0.1) ++close;
    }
    REQUIRE(close > 0);
    REQUIRE(close < int(orbits.size()));
    const propagator engine(two_body_options(method_id::rk4, stabilise_mode::always));
    engine.propagate(batch, 0.0, day, h);
    for (std::size_t i = 0; i < orbits.size(); ++i) {
        swarm_state alone = one_lane(orbits[i].state);
        engine.propagate(alone, 0.0, day, h);
        const double err = position_error(batch, i, kepler_propagate(orbits[i].state, mu, day).r);
        INFO(orbits[i].name << ": " << err << " m from the analytic Kepler state");
        REQUIRE(batch.status(i) == lane_status::ok);
        CHECK(alone.position(0) == batch.position(i));
        CHECK(alone.velocity(0) == batch.velocity(i));
        CHECK(err < 3e-3);
    }
}

TEST_CASE("automatic stabilisation switches per lane: LEO stabilised, GEO Cowell at 60 s", "[encke]") {
    const double mu = constants::mu_earth;
    // Alternating LEO and GEO lanes, so every SIMD batch holds both kinds.
    const std::size_t n = 40;
    swarm_state state(n);
    std::vector<bool> is_leo(n);
    for (std::size_t i = 0; i < n; ++i) {
        is_leo[i] = i % 2 == 0;
        const kepler_elements el = is_leo[i] ? kepler_elements{6778e3 + 1e3 * double(i), 0.002, 0.9, 0.1 * double(i), 0.3, 0.2}
                                             : kepler_elements{42164e3, 0.0002, 0.05, 0.1 * double(i), 0.0, 0.3};
        const cartesian_state c = to_cartesian(el, mu);
        state.set_lane(i, c.r, c.v);
    }
    const swarm_state initial = state;
    propagator_options options;
    options.method = method_id::rk4;
    options.threads = 1;
    set_epoch_iso(options.forces, "2024-03-01T00:00:00");
    const propagator engine(options);
    const double h = 60.0;
    const propagation_summary summary = engine.propagate(state, 0.0, day, h);
    // LEO: 60 s is ~1% of an orbit (> 1e-3); GEO: 60 s is 7e-4 of an orbit.
    for (std::size_t i = 0; i < n; ++i) {
        INFO("lane " << i << (is_leo[i] ? " (LEO)" : " (GEO)"));
        CHECK(state.data(component::stabilised_steps)[i] == (is_leo[i] ? double(summary.steps) : 0.0));
    }
    SECTION("each lane's result is the one it gets alone") {
        for (std::size_t i = 0; i < n; ++i) {
            swarm_state alone(1);
            alone.set_lane(0, initial.position(i), initial.velocity(i));
            engine.propagate(alone, 0.0, day, h);
            INFO("lane " << i);
            CHECK(alone.position(0) == state.position(i));
            CHECK(alone.velocity(0) == state.velocity(i));
            CHECK(alone.data(component::stabilised_steps)[0] == state.data(component::stabilised_steps)[i]);
        }
    }
    SECTION("a threshold above the LEO step fraction keeps everything Cowell") {
        propagator_options high = options;
        high.stabilise_threshold = 0.05;
        swarm_state again = initial;
        propagator(high).propagate(again, 0.0, 600.0, h);
        for (std::size_t i = 0; i < n; ++i) CHECK(again.data(component::stabilised_steps)[i] == 0.0);
    }
}

// With Moon and Sun: the stabilised result after one day against RK8 at 5 s
// (Cowell), and against Orbiter's stabilised step (pure Kepler, perturbations
// dropped), which is what the same day of Kepler steps gives.
TEST_CASE("stabilised steps with Moon and Sun stay close to a fine Cowell reference", "[encke]") {
    const double mu = constants::mu_earth;
    const cartesian_state leo = to_cartesian({6878e3, 0.001, 0.9, 0.3, 0.5, 0.1}, mu);
    propagator_options base;
    base.threads = 1;
    set_epoch_iso(base.forces, "2024-03-01T00:00:00");

    propagator_options reference_options = base;
    reference_options.method = method_id::rk8;
    reference_options.stabilise = stabilise_mode::off;
    swarm_state reference = one_lane(leo);
    propagator(reference_options).propagate(reference, 0.0, day, 5.0);
    const Eigen::Vector3d r_ref = reference.position(0);
    const double kepler_only_error = (kepler_propagate(leo, mu, day).r - r_ref).norm();
    INFO("Kepler-only (perturbations dropped) after one day: " << kepler_only_error << " m");
    REQUIRE(kepler_only_error > 1.0);  // the lunisolar effect is real (~6 m)

    // Where the 20x holds (bench/study_encke_accuracy.cpp prints every method
    // and step): the integration error of the deviation is still the method's,
    // (n h)^p of the perturbation's effect, and the tidal terms' own effect
    // largely averages out over an orbit while that error accumulates along
    // track. RK6 and RK8 keep 20x over 60-600 s, RK4 and Q up to 300 s, SY4
    // at 60 s; L/d (second order) nowhere in this range.
    struct claim {
        method_id m;
        double longest_step;
    };
    const claim claims[] = {{method_id::rk8, 600.0}, {method_id::rk4, 300.0}, {method_id::q, 300.0},
                            {method_id::sy4, 60.0}, {method_id::rk6, 600.0}};
    for (const claim& c : claims) {
        for (const double h : {60.0, 120.0, 300.0, 600.0}) {
            if (h > c.longest_step) continue;
            propagator_options o = base;
            o.method = c.m;
            o.stabilise = stabilise_mode::automatic;
            swarm_state state = one_lane(leo);
            propagator(o).propagate(state, 0.0, day, h);
            const double err = position_error(state, 0, r_ref);
            INFO(method(c.m).name << " at " << h << " s: " << err << " m");
            CHECK(state.data(component::stabilised_steps)[0] == std::ceil(day / h));
            CHECK(err * 20.0 < kepler_only_error);
        }
    }
}

// In automatic mode the decision's tidal terms at the step start are also the
// deviation's stage-0 value (encke_force::start_other); in "always" mode no
// decision evaluates them and stage 0 does. Both are the same function of the
// same state, so a lane stabilised at every step in both modes ends with the
// same bits; a wrong reuse (another position, other stage bodies, a0 left out)
// would not. Methods whose first stage is at the step start, from rest (RK4)
// and through the general stage (L/s, Q); SY4 has none (nothing reused).
TEST_CASE("automatic and forced stabilisation give the same bits with Moon and Sun", "[encke]") {
    const double mu = constants::mu_earth;
    swarm_state init(3);
    for (std::size_t i = 0; i < 3; ++i) {
        const cartesian_state c = to_cartesian({6878e3 + 40e3 * double(i), 0.001 + 0.01 * double(i), 0.9, 0.3 * double(i), 0.5, 0.1}, mu);
        init.set_lane(i, c.r, c.v);
    }
    init.set_extra_acceleration(1, Eigen::Vector3d(1e-6, -2e-6, 3e-7));
    for (const method_id m : {method_id::rk4, method_id::ls, method_id::q, method_id::sy4}) {
        propagator_options o;
        o.method = m;
        o.threads = 1;
        set_epoch_iso(o.forces, "2024-03-01T00:00:00");
        o.stabilise = stabilise_mode::automatic;
        swarm_state automatic = init;
        const propagation_summary summary = propagator(o).propagate(automatic, 0.0, 6 * 3600.0, 60.0);
        o.stabilise = stabilise_mode::always;
        swarm_state always = init;
        propagator(o).propagate(always, 0.0, 6 * 3600.0, 60.0);
        for (std::size_t i = 0; i < 3; ++i) {
            INFO(method(m).name << ", lane " << i);
            REQUIRE(automatic.data(component::stabilised_steps)[i] == double(summary.steps));
            CHECK(automatic.position(i) == always.position(i));
            CHECK(automatic.velocity(i) == always.velocity(i));
        }
    }
}

// The dominance half of the mode decision (kernels/encke.hpp): a lane is
// stabilised when a0 + the tidal terms at its start position (bodies at the
// method's first stage time) are at most 0.1 mu / r^2. SY2's first stage is
// not at the step start, so its decision first tries the root-free bound
// (clearly_dominant) and only takes the exact terms for lanes the bound
// cannot clear (a batch with such a lane takes them for all its lanes); RK4
// takes them always (its stage 0 reuses them). Circular lanes from 7,000 km
// out to 2 million km and a few beside the Moon, with a threshold so low that
// every lane passes the step-fraction half: after one step, stabilised_steps
// must be the rule evaluated here in double, for both methods and every ISA
// (lanes within 1e-6 of the boundary are not compared). The scalar kernel's
// batches are single lanes, so there every lane the bound clears is decided
// by the bound alone: one it cleared wrongly would show, as would an exact
// path left out; the population has lanes of all three kinds (cleared by the
// bound, passing only the exact test, failing it).
TEST_CASE("the central-body dominance decision follows its definition with Moon and Sun", "[encke]") {
    const double mu = constants::mu_earth;
    propagator_options o;
    o.threads = 1;
    set_epoch_iso(o.forces, "2024-03-01T00:00:00");
    o.stabilise = stabilise_mode::automatic;
    o.stabilise_threshold = 1e-12;
    const double h = 10.0;
    const detail::body_ephemeris ephemeris(o.forces);
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < 48; ++i) {
        const double r = 7000e3 * std::pow(2e9 / 7000e3, double(i) / 47.0);
        const double phase = 0.7 * double(i), tilt = 0.3 * double(i % 5);
        positions.emplace_back(r * std::cos(phase), r * std::sin(phase) * std::cos(tilt),
                               r * std::sin(phase) * std::sin(tilt));
    }
    const auto moon_at_epoch = ephemeris.at(0.0).moon;
    const Eigen::Vector3d moon(moon_at_epoch[0], moon_at_epoch[1], moon_at_epoch[2]);
    for (const double offset : {5e6, 2e7, 6e7})
        positions.push_back(moon + Eigen::Vector3d(offset, -0.5 * offset, 0.2 * offset));
    swarm_state init(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Eigen::Vector3d r = positions[i];
        const Eigen::Vector3d v = std::sqrt(mu / r.norm()) * r.unitOrthogonal();
        init.set_lane(i, r, v);
    }
    for (const isa which : {isa::scalar, isa::sse2, isa::avx2, isa::avx512}) {
        if (!isa_supported(which)) continue;
        o.kernel_isa = which;
        for (const method_id m : {method_id::sy2, method_id::rk4}) {
            o.method = m;
            swarm_state state = init;
            propagator(o).propagate(state, 0.0, h, h);
            const double t_first = detail::evaluation_times(m)[0] * h;
            const auto bodies = ephemeris.at(t_first);
            const Eigen::Vector3d body[2] = {{bodies.moon[0], bodies.moon[1], bodies.moon[2]},
                                             {bodies.sun[0], bodies.sun[1], bodies.sun[2]}};
            const double mu_body[2] = {constants::mu_moon, constants::mu_sun};
            int compared = 0, stabilised = 0, cleared_by_bound = 0;
            for (std::size_t i = 0; i < positions.size(); ++i) {
                const Eigen::Vector3d& r = positions[i];
                Eigen::Vector3d other = Eigen::Vector3d::Zero();
                bool cleared =
                    true;  // by the bound of clearly_dominant (a share of a third of half the limit)
                const double share = 0.5 * 0.1 * mu / 3.0 / r.squaredNorm();
                for (int b = 0; b < 2; ++b) {
                    const Eigen::Vector3d d = body[b] - r;
                    other += mu_body[b] * (d / std::pow(d.norm(), 3) - body[b] / std::pow(body[b].norm(), 3));
                    cleared = cleared &&
                              2.0 * mu_body[b] * r.norm() <= share * std::pow(body[b].norm() - r.norm(), 3);
                }
                const double ratio = other.norm() / (0.1 * mu / r.squaredNorm());
                if (std::abs(ratio - 1.0) < 1e-6) continue;
                ++compared;
                const bool expected = ratio < 1.0;
                stabilised += expected;
                cleared_by_bound += cleared;
                INFO(isa_name(which) << ", " << method(m).name << ", lane " << i << " at " << r.norm()
                                     << " m: |other| / limit = " << ratio);
                CHECK(state.data(component::stabilised_steps)[i] == (expected ? 1.0 : 0.0));
            }
            CHECK(compared >= 48);
            CHECK(cleared_by_bound > 8);
            CHECK(stabilised - cleared_by_bound > 2);
            CHECK(compared - stabilised > 8);
        }
    }
}

// Battin's central term is a polynomial in q for |q| <= 1e-4 and the closed
// form beyond (kernels/encke.hpp). A lane thrusting outwards at 0.5 m/s^2
// (its deviation reaches ~900 m, mostly radial, within a 60 s step: q up to
// ~3e-4) takes the closed form, a gently thrusting one (1e-3 m/s^2) never;
// both must follow a fine Cowell run (20 minutes: the strong thrust would
// bring the lane down within 40), and each lane's result must be its own.
TEST_CASE("stabilised thrusting lanes follow a fine Cowell reference, each on its own", "[encke]") {
    const double mu = constants::mu_earth;
    const cartesian_state leo = to_cartesian({6878e3, 0.001, 0.9, 0.3, 0.5, 0.1}, mu);
    const Eigen::Vector3d thrust[2] = {0.5 * leo.r.normalized(), 1e-3 * leo.r.normalized()};
    swarm_state pair(2);
    for (std::size_t i = 0; i < 2; ++i) {
        pair.set_lane(i, leo.r, leo.v);
        pair.set_extra_acceleration(i, thrust[i]);
    }
    const double duration = 1200.0;
    swarm_state reference = pair;
    propagator(two_body_options(method_id::rk8, stabilise_mode::off)).propagate(reference, 0.0, duration, 1.0);
    swarm_state stabilised = pair;
    propagator(two_body_options(method_id::rk8, stabilise_mode::always)).propagate(stabilised, 0.0, duration, 60.0);
    for (std::size_t i = 0; i < 2; ++i) {
        const double moved = (reference.position(i) - kepler_propagate(leo, mu, duration).r).norm();
        const double err = position_error(stabilised, i, reference.position(i));
        INFO("lane " << i << ": thrust moved it " << moved << " m off the Kepler orbit; stabilised RK8 at 60 s is "
                     << err << " m from Cowell RK8 at 1 s");
        CHECK(stabilised.status(i) == lane_status::ok);
        CHECK(moved > 100.0);
        // RK8's error on the deviation at 60 s (n h = 0.07) is ~1e-6 m here
        // (measured), far below a millimetre.
        CHECK(err < 1e-3);
    }
    SECTION("each lane alone gets the same bits") {
        for (std::size_t i = 0; i < 2; ++i) {
            swarm_state alone(1);
            alone.set_lane(0, leo.r, leo.v);
            alone.set_extra_acceleration(0, thrust[i]);
            propagator(two_body_options(method_id::rk8, stabilise_mode::always)).propagate(alone, 0.0, duration, 60.0);
            CHECK(alone.position(0) == stabilised.position(i));
            CHECK(alone.velocity(0) == stabilised.velocity(i));
        }
    }
}

TEST_CASE("the stabilised path gives the same bits on every fused ISA", "[encke][isa]") {
    swarm_state population = test::mixed_population(203, 11);
    propagator_options o;
    o.method = method_id::rk6;
    o.threads = 1;
    o.stabilise = stabilise_mode::always;
    std::vector<swarm_state> results;
    std::vector<isa> fused;
    for (const isa which : supported_isas()) {
        if (which == isa::sse2) continue;  // rounds its multiply-adds twice
        o.kernel_isa = which;
        swarm_state s = population;
        propagator(o).propagate(s, 0.0, 7200.0, 300.0);
        results.push_back(s);
        fused.push_back(which);
    }
    REQUIRE(!results.empty());
    for (std::size_t k = 1; k < results.size(); ++k) {
        INFO(isa_name(fused[0]) << " vs " << isa_name(fused[k]));
        for (int c = 0; c < component_count; ++c) {
            const auto a = results[0].values(static_cast<component>(c));
            const auto b = results[k].values(static_cast<component>(c));
            CHECK(std::equal(a.begin(), a.end(), b.begin()));
        }
    }
    SECTION("SSE2 (unfused) agrees closely") {
        if (!isa_supported(isa::sse2)) return;
        o.kernel_isa = isa::sse2;
        swarm_state s = population;
        propagator(o).propagate(s, 0.0, 7200.0, 300.0);
        for (std::size_t i = 0; i < s.size(); ++i) CHECK(position_error(s, i, results[0].position(i)) < 1e-4);
    }
}

TEST_CASE("stabilisation options are validated", "[encke]") {
    propagator_options o;
    for (const double bad : {0.0, -1e-3, std::nan(""), HUGE_VAL}) {
        o.stabilise_threshold = bad;
        CHECK_THROWS_AS(propagator(o), input_error);
    }
    CHECK(parse_stabilise_mode("auto", "x") == stabilise_mode::automatic);
    CHECK(parse_stabilise_mode("off", "x") == stabilise_mode::off);
    CHECK(parse_stabilise_mode("always", "x") == stabilise_mode::always);
    CHECK_THROWS_WITH(parse_stabilise_mode("sometimes", "--stabilise"),
                      Catch::Contains("--stabilise") && Catch::Contains("'sometimes'"));
}
