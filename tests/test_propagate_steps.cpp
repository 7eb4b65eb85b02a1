// propagator::propagate_steps: a run taken in parts (a checkpointed run, a
// resumed one) gives every array the bits of one propagate() call, whatever
// the parts' boundaries are relative to the driver's 64-step blocks and
// chunks; and the grid is the one propagate() takes.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "attitude_cases.hpp"
#include "population.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

// Every array of the state, bit for bit, statuses and counters included.
bool same_bits(const swarm_state& a, const swarm_state& b) {
    if (a.size() != b.size() || a.has_attitude_arrays() != b.has_attitude_arrays()) return false;
    const std::size_t bytes = a.size() * sizeof(double);
    for (int c = 0; c < component_count; ++c)
        if (std::memcmp(a.data(static_cast<component>(c)), b.data(static_cast<component>(c)), bytes) != 0)
            return false;
    if (a.has_attitude_arrays())
        for (int c = 0; c < attitude_component_count; ++c)
            if (std::memcmp(a.data(static_cast<attitude_component>(c)), b.data(static_cast<attitude_component>(c)),
                            bytes) != 0)
                return false;
    return std::memcmp(a.status_data(), b.status_data(), a.size()) == 0;
}

}  // namespace

TEST_CASE("propagate_steps in parts gives the bits of one propagate call", "[reproducible][checkpoint]") {
    struct run_case {
        method_id method;
        stabilise_mode stabilise;
        bool attitude;
    };
    const run_case cases[] = {
        {method_id::ls, stabilise_mode::automatic, false}, {method_id::ld, stabilise_mode::off, true},
        {method_id::q, stabilise_mode::always, true},      {method_id::rk4, stabilise_mode::automatic, true},
        {method_id::rk8, stabilise_mode::off, false},      {method_id::sy4, stabilise_mode::automatic, true},
        {method_id::sy8, stabilise_mode::always, false},
    };
    // 200 steps of 7.3 s (not a binary fraction: a part that summed its times
    // from its own start would differ) and a shortened last one; parts that start inside
    // blocks, on their boundaries and one step before the end.
    const double step = 7.3, duration = 1463.0;
    const std::vector<std::size_t> cuts = {0, 1, 63, 64, 65, 130, 199, 200, 201};
    REQUIRE(grid_steps(duration, step) == 201);
    for (const run_case& c : cases) {
        INFO("method " << method(c.method).name << ", stabilise " << stabilise_mode_name(c.stabilise)
                       << (c.attitude ? ", attitude" : ""));
        swarm_state initial = test::mixed_population(40, 5);
        if (c.attitude) test::add_bodies(initial);
        propagator_options opt;
        opt.method = c.method;
        opt.stabilise = c.stabilise;
        opt.threads = 1;
        const propagator engine(opt);
        swarm_state whole = initial;
        const propagation_summary one = engine.propagate(whole, 0.0, duration, step);
        CHECK(one.steps == 201);

        swarm_state parts = initial;
        std::size_t steps = 0;
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            steps += engine.propagate_steps(parts, 0.0, duration, step, cuts[i], cuts[i + 1]).steps;
        CHECK(steps == 201);
        CHECK(same_bits(whole, parts));
        // Not vacuous: the run moved every lane, and auto stabilised some.
        CHECK_FALSE(same_bits(whole, initial));
        if (c.stabilise == stabilise_mode::automatic) {
            double stabilised = 0.0;
            for (const double s : whole.values(component::stabilised_steps)) stabilised += s;
            CHECK(stabilised > 0.0);
            CHECK(stabilised < 201.0 * 40.0);
        }
    }
}

TEST_CASE("propagate_steps refuses parts outside the grid", "[checkpoint]") {
    propagator_options opt;
    opt.forces.moon = opt.forces.sun = false;
    const propagator engine(opt);
    swarm_state s = test::mixed_population(8);
    CHECK_THROWS_AS(engine.propagate_steps(s, 0.0, 100.0, 10.0, 5, 5), input_error);
    CHECK_THROWS_AS(engine.propagate_steps(s, 0.0, 100.0, 10.0, 6, 5), input_error);
    CHECK_THROWS_AS(engine.propagate_steps(s, 0.0, 100.0, 10.0, 0, 11), input_error);
    CHECK_THROWS_AS(engine.propagate_steps(s, 0.0, -1.0, 10.0, 0, 1), input_error);
    CHECK(engine.propagate_steps(s, 0.0, 100.0, 10.0, 9, 10).steps == 1);
    CHECK(grid_steps(100.0, 10.0) == 10);
    CHECK(grid_steps(100.5, 10.0) == 11);
    CHECK(grid_steps(5.0, 10.0) == 1);
}
