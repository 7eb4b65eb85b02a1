// Cost of orbit stabilisation (issue 3), per object-step, one thread, best ISA.
// Targets: a fully stabilised population costs at most 3x the Cowell cost of
// the same method and step; a population that mixes stabilised and Cowell
// lanes in every tile costs at most 1.2x what its two halves cost apart.
//
// bm_mode/<method>/<population>/<third bodies>:
//   population 0: LEO at 10 s, stabilisation off (Cowell)
//   population 1: the same, stabilisation always (every lane stabilised)
//   population 2: LEO and GEO lanes alternating, auto at 60 s (LEO lanes
//                 stabilised, GEO lanes Cowell: every SIMD batch of the
//                 input order holds both)
//   population 3: only the LEO half of population 2, auto at 60 s
//   population 4: only the GEO half of population 2, auto at 60 s
// "Apart" = (time of 3 + time of 4) / 2 per object-step; compare with 2.
#include <benchmark/benchmark.h>

#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

constexpr std::size_t objects = 16384;

cartesian_state leo(std::size_t i) {
    return to_cartesian({6778e3 + 1000.0 * double(i % 997), 0.001, 0.9, 0.1 * double(i % 13), 0.0, 0.001 * double(i)},
                        constants::mu_earth);
}
cartesian_state geo(std::size_t i) {
    return to_cartesian({42164e3 + 10.0 * double(i % 101), 0.0002, 0.01, 0.1 * double(i % 7), 0.0, 0.003 * double(i)},
                        constants::mu_earth);
}

swarm_state population(int kind) {
    swarm_state s(objects);
    for (std::size_t i = 0; i < objects; ++i) {
        cartesian_state c;
        if (kind <= 1) c = leo(i);
        else if (kind == 2) c = i % 2 == 0 ? leo(i) : geo(i);
        else if (kind == 3) c = leo(2 * i);
        else c = geo(2 * i + 1);
        s.set_lane(i, c.r, c.v);
    }
    return s;
}

void bm_mode(benchmark::State& bs) {
    const auto m = static_cast<method_id>(bs.range(0));
    const int kind = int(bs.range(1));
    propagator_options opt;
    opt.method = m;
    opt.threads = 1;
    opt.forces.moon = opt.forces.sun = bs.range(2) != 0;
    opt.stabilise = kind == 0 ? stabilise_mode::off : kind == 1 ? stabilise_mode::always : stabilise_mode::automatic;
    const double h = kind <= 1 ? 10.0 : 60.0;
    const propagator prop(opt);
    swarm_state s = population(kind);
    const std::size_t steps = 128;  // two blocks per call
    double t = 0.0;
    for (auto _ : bs) {
        prop.propagate(s, t, h * double(steps), h);
        t += h * double(steps);
        benchmark::DoNotOptimize(s.data(component::x));
    }
    const double object_steps = double(objects) * double(steps) * double(bs.iterations());
    bs.counters["time_per_object_step"] =
        benchmark::Counter(object_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    double stabilised = 0.0;
    for (const double c : s.values(component::stabilised_steps)) stabilised += c;
    bs.counters["stabilised_fraction"] = stabilised / object_steps;
    static const char* names[] = {"cowell", "stabilised", "mixed", "leo-half", "geo-half"};
    bs.SetLabel(std::string(method(m).name) + " " + names[kind] + (bs.range(2) ? " earth+moon+sun" : " earth"));
}

void mode_args(benchmark::internal::Benchmark* b) {
    for (const method_id m : {method_id::rk4, method_id::rk8, method_id::q, method_id::ls, method_id::sy4,
                              method_id::sy8, method_id::rk2b})
        for (int kind = 0; kind < 5; ++kind)
            for (int bodies : {0, 1}) b->Args({int(m), kind, bodies});
}

}  // namespace

BENCHMARK(bm_mode)->Apply(mode_args)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
