// Throughput of the batch propagator, object-steps per second.
// Reference numbers (issue 2): RK4, two-body, 65,536 objects, one thread, on the
// 2-core AVX-512 development machine: target <= 3 ns per object-step; a
// hand-written AVX-512 kernel reaches ~2 ns, a plain scalar loop ~110 ns.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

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
    if (!isa_supported(which)) {
        bs.SkipWithError("ISA not supported here");
        return;
    }
    propagator_options opt;
    opt.method = m;
    opt.threads = unsigned(bs.range(2));
    opt.kernel_isa = which;
    opt.forces.moon = opt.forces.sun = bs.range(4) != 0;
    // Cowell: at 10 s a LEO lane would be stabilised (bench_encke.cpp measures that).
    opt.stabilise = stabilise_mode::off;
    const propagator prop(opt);
    swarm_state s = circular_population(n);
    // 640 steps = 10 blocks per call: a one-block call also measures waking the
    // TBB workers (1 ms here), which a real run pays once.
    const std::size_t steps = 640;
    double t = 0.0;
    for (auto _ : bs) {
        prop.propagate(s, t, 10.0 * steps, 10.0);
        t += 10.0 * steps;
        benchmark::DoNotOptimize(s.data(component::x));
    }
    const double object_steps = double(n) * double(steps) * double(bs.iterations());
    bs.counters["object_steps_per_s"] = benchmark::Counter(object_steps, benchmark::Counter::kIsRate);
    // Seconds per object-step, printed with an SI prefix (e.g. "2.5n" = 2.5 ns).
    bs.counters["time_per_object_step"] =
        benchmark::Counter(object_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
