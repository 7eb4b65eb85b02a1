// The throughput suite of issue 5, one binary and one JSON for everything:
//
//   propagate/...     the batch propagator: method x ISA x bodies x population
//                     x objects x threads
//   scalar_loop/...   the baseline: one vessel at a time, array of structures,
//                     plain doubles (bench/scalar_loop.hpp)
//   gravity_limit/... the yardstick: bare point-mass accelerations, SoA, in L1
//                     (bench/gravity_limit.hpp): evaluations per second that
//                     IEEE sqrt and div allow here
//
// --cases=fast (default; a few minutes), table1 (what scripts/table1.py needs
// for README's modern Table 1) or full (the whole matrix: 16 methods x 6 sizes x
// 2 threads x every ISA x 2 force models, 1,744 cases; an estimated 20-30
// min with --benchmark_min_time=0.2, not yet timed end to end). --benchmark_filter narrows any set further;
// the names are key:value paths, e.g.
//   propagate/method:rk4/isa:avx512/bodies:earth/population:cowell/attitude:off/objects:65536/threads:1
//
// Every iteration is one propagate() call of `steps` steps of 10 s (counter
// steps_per_call), sized to ~0.1 s of work at one thread (at most one day,
// 8,640 steps; at least a 64-step block, see steps_per_call), so a call pays
// the wake-up of TBB's workers once, as a real run does. States are reset to the start population before they
// pass one day.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "body_ephemeris.hpp"
#include "gravity_limit_api.hpp"
#include "kernel_dispatch.hpp"
#include "population.hpp"
#include "scalar_loop.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr double step_seconds = 10.0;
constexpr double horizon_seconds = 86400.0;  // states restart from the population after a day
constexpr double work_per_call_ns = 1e8;
constexpr double max_call_ns = 2e9;

const std::vector<std::size_t> all_sizes = {1, 64, 1024, 16384, 262144, 1048576};

// Populations of the matrix (the same LEO objects, a = 6,778 .. 7,774 km, at
// 10 s steps, i.e. 1.47e-3 .. 1.81e-3 of an orbit per step):
//   cowell:     stabilisation off;
//   stabilised: automatic at the default threshold 1e-3: every object is
//               stabilised at every step;
//   mixed:      automatic at threshold 1.62e-3: the lower half by
//               semi-major axis is stabilised, the upper half Cowell.
//               (bench_encke.cpp mixes them lane by lane, LEO beside GEO.)
//  HOOK (issue 4, attitude): `attitude:on` with objects that carry a
//  rotational state; available_attitude() lists the settings that exist.
enum class population_kind { cowell, stabilised, mixed };

const char* population_name(population_kind k) {
    switch (k) {
        case population_kind::cowell: return "cowell";
        case population_kind::stabilised: return "stabilised";
        case population_kind::mixed: return "mixed";
    }
    return "?";
}
std::vector<population_kind> available_populations() {
    return {population_kind::cowell, population_kind::stabilised, population_kind::mixed};
}
std::vector<bool> available_attitude() { return {false}; }

void configure(propagator_options& opt, population_kind kind, bool attitude) {
    if (attitude) throw std::logic_error("bench: attitude is not implemented yet");
    switch (kind) {
        case population_kind::cowell: opt.stabilise = stabilise_mode::off; break;
        case population_kind::stabilised: opt.stabilise = stabilise_mode::automatic; break;
        case population_kind::mixed:
            opt.stabilise = stabilise_mode::automatic;
            opt.stabilise_threshold = 1.62e-3;
            break;
    }
}

// Rough ns per force evaluation per object at one thread (README figures),
// only to size the work per call.
double ns_per_evaluation(isa which, int bodies) {
    const double two_body[isa_count] = {17.0, 3.3, 1.5, 0.7};
    return two_body[int(which)] * (bodies == 0 ? 1.0 : 2.3);
}

// ~0.1 s of work; for the propagator at least one whole 64-step block when
// that takes under 2 s: with fewer steps a large population would be streamed
// from memory for each call (a tile stays in L2 only within a call), which a
// real run of thousands of steps does not do. (The scalar loop computes far
// longer per byte; its calls are just ~0.1 s.)
std::size_t steps_per_call(std::size_t objects, double ns_per_object_step, bool whole_block) {
    const double per_step_ns = double(objects) * ns_per_object_step;
    double steps = std::round(work_per_call_ns / per_step_ns);
    if (whole_block && steps < 64.0) steps = 64.0 * per_step_ns <= max_call_ns ? 64.0 : std::floor(max_call_ns / per_step_ns);
    return std::size_t(std::clamp(steps, 1.0, horizon_seconds / step_seconds));
}

force_model bodies_model(int bodies) {
    force_model f;
    f.moon = f.sun = bodies != 0;
    return f;
}
const char* bodies_name_of(int bodies) { return bodies ? "earth_moon_sun" : "earth"; }

void set_rate_counters(benchmark::State& bs, double object_steps, int evaluations, double bytes,
                       std::size_t steps) {
    using C = benchmark::Counter;
    bs.counters["object_steps_per_s"] = C(object_steps, C::kIsRate);
    // Seconds per object-step, printed with an SI prefix ("2.5n" = 2.5 ns).
    bs.counters["time_per_object_step"] = C(object_steps, C::kIsRate | C::kInvert);
    bs.counters["evals_per_s"] = C(object_steps * evaluations, C::kIsRate);
    bs.counters["evaluations_per_step"] = evaluations;
    bs.counters["bytes_per_object"] = bytes;
    bs.counters["steps_per_call"] = double(steps);
}

struct propagate_case {
    method_id method;
    isa which;
    int bodies;  // 0 = two-body, 2 = Moon and Sun
    population_kind population;
    bool attitude;
    std::size_t objects;
    unsigned threads;
};

void run_propagate(benchmark::State& bs, propagate_case c) {
    if (!isa_supported(c.which)) {
        bs.SkipWithError("ISA not supported here");
        return;
    }
    propagator_options opt;
    opt.method = c.method;
    opt.threads = c.threads;
    opt.kernel_isa = c.which;
    opt.forces = bodies_model(c.bodies);
    configure(opt, c.population, c.attitude);
    const propagator prop(opt);
    const swarm_state& start = bench::cached_population(c.objects);
    swarm_state s = start;
    const int evals = method(c.method).evaluations_per_step;
    const std::size_t steps = steps_per_call(c.objects, evals * ns_per_evaluation(c.which, c.bodies), true);
    const double span = double(steps) * step_seconds;
    double t = 0.0;
    std::size_t failed = 0;
    for (auto _ : bs) {
        if (t + span > horizon_seconds) {
            bs.PauseTiming();
            s = start;
            t = 0.0;
            bs.ResumeTiming();
        }
        failed += prop.propagate(s, t, span, step_seconds).lanes_failed;
        t += span;
        benchmark::DoNotOptimize(s.data(component::x));
    }
    if (failed != 0) bs.SkipWithError("lanes failed: the figures would not be a propagation");
    set_rate_counters(bs, double(c.objects) * double(steps) * double(bs.iterations()), evals,
                      double(s.bytes()) / double(c.objects), steps);
    // Share of this call's object-steps taken stabilised (the counts start from the population's zeros).
    double stabilised = 0.0;
    for (const double n : s.values(component::stabilised_steps)) stabilised += n;
    const double t_steps = t / step_seconds;
    bs.counters["stabilised_fraction"] = t_steps > 0.0 ? stabilised / (double(c.objects) * t_steps) : 0.0;
}

void run_scalar_loop(benchmark::State& bs, method_id m, int bodies, std::size_t objects) {
    const bench::scalar_loop loop(m, bodies_model(bodies));
    const std::vector<bench::vessel> start = bench::vessels_of(bench::cached_population(objects));
    std::vector<bench::vessel> v = start;
    const int evals = method(m).evaluations_per_step;
    const std::size_t steps = steps_per_call(objects, evals * ns_per_evaluation(isa::scalar, bodies), false);
    double t = 0.0;
    std::size_t failed = 0;
    for (auto _ : bs) {
        if (t + double(steps) * step_seconds > horizon_seconds) {
            bs.PauseTiming();
            v = start;
            t = 0.0;
            bs.ResumeTiming();
        }
        failed += loop.propagate(v, t, steps, step_seconds);
        t += double(steps) * step_seconds;
        benchmark::DoNotOptimize(v.data());
    }
    if (failed != 0) bs.SkipWithError("vessels stopped: the figures would not be a propagation");
    set_rate_counters(bs, double(objects) * double(steps) * double(bs.iterations()), evals,
                      double(sizeof(bench::vessel)), steps);
}

// Each thread evaluates its own L1-resident lanes.
void run_gravity_limit(benchmark::State& bs, isa which, int bodies) {
    if (!isa_supported(which)) {
        bs.SkipWithError("ISA not supported here");
        return;
    }
    const kernels::gravity_limit_table& table = bench::gravity_limit_for(which);
    constexpr std::size_t lanes = 512;  // 6 arrays x 4 KiB: in L1
    constexpr std::size_t repeats = 256;
    swarm_state arrays = bench::circular_population(lanes);  // x, y, z in; ax0.. as the sums
    const kernels::gravity_limit_arrays g{arrays.data(component::x),   arrays.data(component::y),
                                          arrays.data(component::z),   arrays.data(component::ax0),
                                          arrays.data(component::ay0), arrays.data(component::az0), lanes};
    const force_model forces = bodies_model(bodies);
    const detail::body_ephemeris ephemeris(forces);
    const kernels::stage_bodies st = detail::stage_bodies_at(forces, ephemeris, 0.0);
    for (auto _ : bs) {
        table.run[bodies](g, st, constants::mu_earth, repeats);
        benchmark::DoNotOptimize(arrays.data(component::ax0));
    }
    using C = benchmark::Counter;
    const double evals = double(lanes * repeats) * double(bs.iterations());
    bs.counters["evals_per_s"] = C(evals, C::kIsRate);
    // Per evaluation and thread (the threads' rates are summed in evals_per_s).
    bs.counters["time_per_eval"] = C(evals, C::kIsRate | C::kInvert | C::kAvgThreads);
    bs.counters["point_masses"] = 1 + bodies;
}

std::string propagate_name(const propagate_case& c) {
    return std::string("propagate/method:") + std::string(method(c.method).name) +
           "/isa:" + std::string(isa_name(c.which)) + "/bodies:" + bodies_name_of(c.bodies) +
           "/population:" + population_name(c.population) + "/attitude:" + (c.attitude ? "on" : "off") +
           "/objects:" + std::to_string(c.objects) + "/threads:" + std::to_string(c.threads);
}

void add_propagate(method_id m, isa which, int bodies, std::size_t n, unsigned threads,
                   const std::vector<population_kind>& populations = {population_kind::cowell}) {
    for (const population_kind k : populations)
        for (const bool attitude : available_attitude()) {
            const propagate_case c{m, which, bodies, k, attitude, n, threads};
            benchmark::RegisterBenchmark(propagate_name(c).c_str(), run_propagate, c)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
}

void add_scalar_loop(method_id m, int bodies, std::size_t n) {
    const std::string name = std::string("scalar_loop/method:") + std::string(method(m).name) +
                             "/bodies:" + bodies_name_of(bodies) + "/objects:" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), run_scalar_loop, m, bodies, n)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

void add_gravity_limit(isa which, int bodies) {
    const std::string name =
        std::string("gravity_limit/isa:") + std::string(isa_name(which)) + "/bodies:" + bodies_name_of(bodies);
    benchmark::RegisterBenchmark(name.c_str(), run_gravity_limit, which, bodies)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime()
        ->Threads(1)
        ->Threads(2);
}

std::vector<method_id> all_methods() {
    std::vector<method_id> m;
    for (const method_info& info : method_registry()) m.push_back(info.id);
    return m;
}

// The headline figures of README's performance section (issue 5's targets).
void register_fast() {
    const isa best = best_isa();
    for (const isa which : supported_isas()) add_propagate(method_id::rk4, which, 0, 65536, 1);
    add_propagate(method_id::rk4, best, 2, 65536, 1);
    for (const std::size_t n : {std::size_t(16384), std::size_t(262144), std::size_t(1048576)})
        for (const unsigned threads : {1u, 2u}) add_propagate(method_id::rk4, best, 0, n, threads);
    add_propagate(method_id::rk4, best, 0, 65536, 2);
    // Orbit stabilisation's cost beside Cowell (issue 3; bench_encke.cpp has more).
    for (const int bodies : {0, 2})
        add_propagate(method_id::rk4, best, bodies, 65536, 1,
                      {population_kind::stabilised, population_kind::mixed});
    add_scalar_loop(method_id::rk4, 0, 65536);
    add_scalar_loop(method_id::rk4, 2, 65536);
    add_gravity_limit(best, 0);
    add_gravity_limit(best, 2);
}

// What scripts/table1.py reads: every method with Earth, Moon and Sun (the
// technote's three point sources), one object and 1M objects.
void register_table1() {
    const isa best = best_isa();
    for (const method_id m : all_methods()) {
        add_propagate(m, best, 2, 1, 1);
        add_propagate(m, best, 2, 1048576, 1);
        add_propagate(m, best, 2, 1048576, 2);
        add_scalar_loop(m, 2, 1048576);
    }
    add_gravity_limit(best, 0);
    add_gravity_limit(best, 2);
}

void register_full() {
    for (const isa which : supported_isas()) {
        for (const method_id m : all_methods())
            for (const int bodies : {0, 2})
                for (const std::size_t n : all_sizes)
                    for (const unsigned threads : {1u, 2u})
                        add_propagate(m, which, bodies, n, threads, available_populations());
        add_gravity_limit(which, 0);
        add_gravity_limit(which, 2);
    }
    for (const method_id m : all_methods())
        for (const int bodies : {0, 2})
            for (const std::size_t n : all_sizes) add_scalar_loop(m, bodies, n);
}

}  // namespace

int main(int argc, char** argv) {
    std::string cases = "fast";
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (i > 0 && std::strncmp(argv[i], "--cases=", 8) == 0)
            cases = argv[i] + 8;
        else
            args.push_back(argv[i]);
    }
    if (cases == "fast") {
        register_fast();
    } else if (cases == "table1") {
        register_table1();
    } else if (cases == "full") {
        register_full();
    } else {
        std::fprintf(stderr, "bench_propagate: --cases=%s: expected fast, table1 or full\n", cases.c_str());
        return 2;
    }
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
    benchmark::AddCustomContext("swarmprop_cases", cases);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
