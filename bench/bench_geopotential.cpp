// The cost of the geopotential (issue 20, phase 1): RK4 per object-step,
// 65,536 LEO objects (bench/population.hpp), one thread, the default ISA,
// Earth + Moon + Sun with the Earth a point mass or EGM2008 of degree and
// order 4, 8, 36. One iteration is one propagate() call of 64 steps of 10 s
// (one block: every stage's GCRS -> ITRS matrix is computed by the driver,
// once per stage for all lanes, and timed with the kernels).
//
//   build/bench/bench_geopotential --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Counter ns_per_object_step: wall time / (objects x steps).
#include <benchmark/benchmark.h>

#include <string>

#include "population.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr std::size_t objects = 65536;
constexpr std::size_t steps = 64;
constexpr double step_seconds = 10.0;

void geopotential_step(benchmark::State& run, int degree) {
    propagator_options opt;
    opt.method = method_id::rk4;
    opt.threads = 1;
    opt.stabilise = stabilise_mode::off;
    opt.environment.geopotential_degree = degree;
    const propagator prop(opt);
    swarm_state state = bench::cached_population(objects);
    double t = 0.0;
    for (auto _ : run) {
        prop.propagate(state, t, double(steps) * step_seconds, step_seconds);
        t += double(steps) * step_seconds;
        benchmark::DoNotOptimize(state.data(component::x));
    }
    run.counters["ns_per_object_step"] = benchmark::Counter(
        double(objects * steps) * double(run.iterations()) * 1e-9,
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    run.SetLabel(degree == 0 ? "point-mass Earth + Moon + Sun"
                               : "EGM2008 " + std::to_string(degree) + "x" + std::to_string(degree) +
                                     " + Moon + Sun");
}

}  // namespace

BENCHMARK_CAPTURE(geopotential_step, degree:0, 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(geopotential_step, degree:4, 4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(geopotential_step, degree:8, 8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(geopotential_step, degree:36, 36)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
