// Throughput of the batch propagator, object-steps per second.
// Reference numbers (issue 2): RK4, two-body, 65,536 objects, one thread, on the
// 2-core AVX-512 development machine: target <= 3 ns per object-step; a
// hand-written AVX-512 kernel reaches ~2 ns, a plain scalar loop ~110 ns.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "propagation_loop.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

swarm_state circular_population(std::size_t n) {
    swarm_state s(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 6778e3 + 1000.0 * double(i % 997);
        const double phase = 0.001 * double(i);
        const kepler_elements el{a, 0.001, 0.9, 0.1 * double(i % 13), 0.0, phase};
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        s.set_lane(i, c.r, c.v);
    }
    return s;
}

// Args: method, objects, threads, isa, third bodies (0 or 1 = moon+sun).
void bm_propagate(benchmark::State& bs) {
    const auto m = static_cast<method_id>(bs.range(0));
    const auto n = static_cast<std::size_t>(bs.range(1));
    const auto which = static_cast<isa>(bs.range(3));
    propagator_options opt;
    if (!bench::options_for(bs, m, which, unsigned(bs.range(2)), bs.range(4) != 0, opt)) return;
    const propagator prop(opt);
    swarm_state s = circular_population(n);
    const double object_steps = bench::time_propagation(bs, prop, s);
    bs.counters["object_steps_per_s"] = benchmark::Counter(object_steps, benchmark::Counter::kIsRate);
    bs.counters["evals_per_s"] = benchmark::Counter(object_steps * method(m).evaluations_per_step,
                                                    benchmark::Counter::kIsRate);
    bs.SetLabel(std::string(method(m).name) + " " + std::string(isa_name(which)) +
                (bs.range(4) ? " earth,moon,sun" : " earth"));
}

void rk4_headline(benchmark::internal::Benchmark* b) {
    for (int i = 0; i < isa_count; ++i) b->Args({int(method_id::rk4), 65536, 1, i, 0});
    b->Args({int(method_id::rk4), 65536, 1, int(isa::avx512), 1});
    b->Args({int(method_id::rk4), 65536, 2, int(isa::avx512), 0});
}

void every_method(benchmark::internal::Benchmark* b) {
    for (int m = 0; m < method_count; ++m) b->Args({m, 65536, 1, int(best_isa()), 1});
}

}  // namespace

BENCHMARK(bm_propagate)->Apply(rk4_headline)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(bm_propagate)->Apply(every_method)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
