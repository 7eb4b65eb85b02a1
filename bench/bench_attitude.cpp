// Cost of the coupled orbit-attitude propagation (SPEC section 5) against the
// orbit alone, per object-step. Reference (issue 4): coupled RK4 at most 3x
// the linear-only RK4 with the same bodies (65,536 objects, one thread,
// two-body gravity, gravity-gradient torque on).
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

// Args: method, objects, attitude (0, 1, 2 as above), isa.
void bm_attitude(benchmark::State& bs) {
    const auto m = static_cast<method_id>(bs.range(0));
    const auto n = static_cast<std::size_t>(bs.range(1));
    const int attitude = int(bs.range(2));
    const auto which = static_cast<isa>(bs.range(3));
    propagator_options opt;
    if (!bench::options_for(bs, m, which, 1, false, opt)) return;
    const propagator prop(opt);
    swarm_state s = population(n, attitude);
    bench::time_propagation(bs, prop, s);
    bs.SetLabel(std::string(method(m).name) + " " + std::string(isa_name(which)) +
                (attitude == 1 ? " orbit+attitude" : attitude == 2 ? " orbit only, attitude arrays" : " orbit only"));
}

void cases(benchmark::internal::Benchmark* b) {
    for (const int which : {int(isa::avx512), int(isa::scalar)}) {
        b->Args({int(method_id::rk4), 65536, 0, which});
        b->Args({int(method_id::rk4), 65536, 1, which});
    }
    b->Args({int(method_id::rk4), 65536, 2, int(isa::avx512)});
    for (const method_id m : {method_id::rk8, method_id::q, method_id::sy4}) {
        b->Args({int(m), 65536, 0, int(isa::avx512)});
        b->Args({int(m), 65536, 1, int(isa::avx512)});
    }
}

}  // namespace

BENCHMARK(bm_attitude)->Apply(cases)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
