// Cost of the coupled orbit-attitude propagation (SPEC section 5) against the
// orbit alone, per object-step. Reference (issue 4): coupled RK4 at most 3x
// the linear-only RK4 with the same bodies (65,536 objects, one thread,
// gravity-gradient torque on). Every case names its stabilisation mode: the
// primary comparison is stabilise = off (Cowell) for both, two-body and
// Earth+Moon+Sun; with the default (automatic) these 10 s LEO steps are taken
// stabilised (Encke), reported as a second figure. Compare the two of a pair
// from the same run, interleaved (a shared machine's load shifts within
// seconds), e.g.
//   bench_attitude --benchmark_repetitions=11 --benchmark_enable_random_interleaving=true
//                  --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "propagation_loop.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

// Near-circular LEO orbits. attitude 1: tumbling asymmetric bodies on every
// lane; 2: attitude arrays but no lane with attitude (what plain lanes pay in
// a mixed run: the attitude kernel skips their batches).
swarm_state population(std::size_t n, int attitude) {
    swarm_state s(n);
    if (attitude == 2) s.enable_attitude();
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 6778e3 + 1000.0 * double(i % 997);
        const kepler_elements el{a, 0.001, 0.9, 0.1 * double(i % 13), 0.0, 0.001 * double(i)};
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        s.set_lane(i, c.r, c.v);
        if (attitude != 1) continue;
        rigid_body_state b;
        b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * double(i % 628), Eigen::Vector3d(1, 2, 3).normalized()));
        b.inertia = {100.0 + double(i % 7), 120.0, 40.0 + double(i % 5)};
        b.angular_velocity = {1e-3 * double(i % 11), -2e-3, 5e-4 * double(i % 3)};
        s.set_attitude(i, b);
    }
    return s;
}

// Args: method, objects, attitude (0, 1, 2 as above), isa, stabilise mode,
// third bodies (0: two-body, 1: Earth+Moon+Sun).
void bm_attitude(benchmark::State& bs) {
    const auto m = static_cast<method_id>(bs.range(0));
    const auto n = static_cast<std::size_t>(bs.range(1));
    const int attitude = int(bs.range(2));
    const auto which = static_cast<isa>(bs.range(3));
    const auto stabilise = static_cast<stabilise_mode>(bs.range(4));
    const bool third_bodies = bs.range(5) != 0;
    propagator_options opt;
    if (!bench::options_for(bs, m, which, 1, third_bodies, opt)) return;
    opt.stabilise = stabilise;
    const propagator prop(opt);
    swarm_state s = population(n, attitude);
    bench::time_propagation(bs, prop, s);
    bs.SetLabel(std::string(method(m).name) + " " + std::string(isa_name(which)) + " stabilise=" +
                stabilise_mode_name(stabilise) + (third_bodies ? " Earth+Moon+Sun" : " two-body") +
                (attitude == 1   ? " orbit+attitude"
                 : attitude == 2 ? " orbit only, attitude arrays"
                                 : " orbit only"));
}

void cases(benchmark::internal::Benchmark* b) {
    const int rk4 = int(method_id::rk4), avx512 = int(isa::avx512);
    const int off = int(stabilise_mode::off), automatic = int(stabilise_mode::automatic);
    // The primary pairs (Cowell), then the stabilised ones (the default mode).
    for (const int mode : {off, automatic})
        for (const int bodies : {0, 1})
            for (const int attitude : {0, 1}) b->Args({rk4, 65536, attitude, avx512, mode, bodies});
    b->Args({rk4, 65536, 0, int(isa::scalar), off, 0});
    b->Args({rk4, 65536, 1, int(isa::scalar), off, 0});
    b->Args({rk4, 65536, 2, avx512, off, 0});
    for (const method_id m : {method_id::rk8, method_id::q, method_id::sy4}) {
        b->Args({int(m), 65536, 0, avx512, off, 0});
        b->Args({int(m), 65536, 1, avx512, off, 0});
    }
}

}  // namespace

BENCHMARK(bm_attitude)->Apply(cases)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
