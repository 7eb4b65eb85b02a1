// The cost of the near-Earth environment (issue 20, SPEC section 8): RK4 per
// object-step, 65,536 LEO objects (bench/population.hpp), one thread, the
// default ISA, Earth + Moon + Sun with the Earth a point mass or EGM2008 of
// degree and order 4, 8, 36, with drag (Vallado's exponential atmosphere or
// Harris-Priester, C_D A/m = 0.01 m^2/kg for every object), with radiation
// pressure (C_R A/m = 0.01 m^2/kg), and 8x8 with both (the target:
// at most 2.5x the point-mass step). One iteration is one propagate() call of
// 64 steps of 10 s (one block: the driver's work per stage - the GCRS -> ITRS
// matrix, the Sun, the bulge's apex - is timed with the kernels).
//
//   build/bench/bench_environment --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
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

struct case_options {
    int degree;
    atmosphere_model atmosphere;
    bool radiation_pressure;
    const char* label;
};

void environment_step(benchmark::State& run, case_options c) {
    propagator_options opt;
    opt.method = method_id::rk4;
    opt.threads = 1;
    opt.stabilise = stabilise_mode::off;
    opt.environment.geopotential_degree = c.degree;
    opt.environment.atmosphere = c.atmosphere;
    const propagator prop(opt);
    swarm_state state = bench::cached_population(objects);
    const bool drag = c.atmosphere != atmosphere_model::off;
    if (drag || c.radiation_pressure)
        for (std::size_t i = 0; i < objects; ++i)
            state.set_area_mass(i, drag ? 0.01 : 0.0, c.radiation_pressure ? 0.01 : 0.0);
    double t = 0.0;
    for (auto _ : run) {
        prop.propagate(state, t, double(steps) * step_seconds, step_seconds);
        t += double(steps) * step_seconds;
        benchmark::DoNotOptimize(state.data(component::x));
    }
    run.counters["ns_per_object_step"] = benchmark::Counter(
        double(objects * steps) * double(run.iterations()) * 1e-9,
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    run.SetLabel(c.label);
}

constexpr auto off = atmosphere_model::off;
constexpr auto exponential = atmosphere_model::exponential;
constexpr auto harris_priester = atmosphere_model::harris_priester;

}  // namespace

#define SWARMPROP_ENVIRONMENT_CASE(name, ...)                                              \
    BENCHMARK_CAPTURE(environment_step, name, case_options{__VA_ARGS__})                   \
        ->Unit(benchmark::kMillisecond)                                                    \
        ->UseRealTime()
SWARMPROP_ENVIRONMENT_CASE(point_mass, 0, off, false, "point-mass Earth + Moon + Sun");
SWARMPROP_ENVIRONMENT_CASE(geopotential_4, 4, off, false, "EGM2008 4x4 + Moon + Sun");
SWARMPROP_ENVIRONMENT_CASE(geopotential_8, 8, off, false, "EGM2008 8x8 + Moon + Sun");
SWARMPROP_ENVIRONMENT_CASE(geopotential_36, 36, off, false, "EGM2008 36x36 + Moon + Sun");
SWARMPROP_ENVIRONMENT_CASE(drag_exponential, 0, exponential, false, "point mass + exponential drag");
SWARMPROP_ENVIRONMENT_CASE(drag_harris_priester, 0, harris_priester, false, "point mass + Harris-Priester drag");
SWARMPROP_ENVIRONMENT_CASE(radiation_pressure, 0, off, true, "point mass + SRP");
SWARMPROP_ENVIRONMENT_CASE(geopotential_8_drag_srp, 8, exponential, true, "EGM2008 8x8 + exponential drag + SRP");

BENCHMARK_MAIN();
