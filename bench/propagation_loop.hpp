// The timed loop shared by the propagation benchmarks: 640 steps of 10 s per
// iteration, continuing in time; returns the object-steps done.
#pragma once

#include <benchmark/benchmark.h>

#include "swarmprop/propagator.hpp"

namespace swarmprop::bench {

// The options of one benchmark; false (and the benchmark marked skipped)
// when the ISA is not supported here.
inline bool options_for(benchmark::State& bs, method_id m, isa which, unsigned threads, bool third_bodies,
                        propagator_options& opt) {
    if (!isa_supported(which)) {
        bs.SkipWithError("ISA not supported here");
        return false;
    }
    opt.method = m;
    opt.threads = threads;
    opt.kernel_isa = which;
    opt.forces.moon = opt.forces.sun = third_bodies;
    return true;
}

inline double time_propagation(benchmark::State& bs, const propagator& prop, swarm_state& s) {
    // 640 steps = 10 blocks per call: a one-block call also measures waking the
    // TBB workers (1 ms here), which a real run pays once.
    const std::size_t steps = 640;
    double t = 0.0;
    for (auto _ : bs) {
        prop.propagate(s, t, 10.0 * steps, 10.0);
        t += 10.0 * steps;
        benchmark::DoNotOptimize(s.data(component::x));
    }
    const double object_steps = double(s.size()) * double(steps) * double(bs.iterations());
    // Seconds per object-step, printed with an SI prefix (e.g. "2.5n" = 2.5 ns).
    bs.counters["time_per_object_step"] =
        benchmark::Counter(object_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    return object_steps;
}

}  // namespace swarmprop::bench
