// Memory study of issue 5: a population of N objects (default 10 million)
// propagates, and the program prints the state's bytes per object and the
// process's peak resident set (VmHWM of /proc/self/status) before and after.
// (That a call allocates nothing per step is a test:
// tests/test_no_allocation_per_step.cpp.)
//
//   build/bench/study_memory [objects] [threads] [steps]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "population.hpp"
#include "swarmprop/propagator.hpp"

namespace {

// "VmHWM:   123456 kB" -> 123456 (kB); -1 if absent.
long status_kb(const std::string& key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
    return -1;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace swarmprop;
    const std::size_t objects = argc > 1 ? std::stoull(argv[1]) : 10'000'000;
    const unsigned threads = argc > 2 ? unsigned(std::stoul(argv[2])) : 2;
    const std::size_t steps = argc > 3 ? std::stoull(argv[3]) : 64;
    const long hwm_start = status_kb("VmHWM");

    swarm_state state = bench::circular_population(objects);
    const long hwm_population = status_kb("VmHWM");
    propagator_options opt;  // RK4, Earth + Moon + Sun
    opt.threads = threads;
    const propagator prop(opt);

    std::size_t failed = 0;
    auto timed_call = [&](double t0, std::size_t n_steps) {
        const auto t_start = std::chrono::steady_clock::now();
        const propagation_summary s = prop.propagate(state, t0, 10.0 * double(n_steps), 10.0);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        failed += s.lanes_failed;
        return seconds;
    };
    const double first_s = timed_call(0.0, steps);
    const double second_s = timed_call(10.0 * double(steps), 4 * steps);

    std::printf("objects                     %zu\n", objects);
    std::printf("method, bodies, threads     rk4, earth+moon+sun, %u\n", prop.thread_count());
    std::printf("state bytes per object      %.2f (swarm_state::bytes() / objects)\n",
                double(state.bytes()) / double(objects));
    std::printf("VmHWM at start              %ld kB\n", hwm_start);
    std::printf("VmHWM after population      %ld kB\n", hwm_population);
    std::printf("VmHWM after propagation     %ld kB (%.1f bytes per object)\n", status_kb("VmHWM"),
                double(status_kb("VmHWM")) * 1024.0 / double(objects));
    std::printf("first call   %5zu steps     %.3f s\n", steps, first_s);
    std::printf("second call  %5zu steps     %.3f s (%.2f ns per object-step)\n", 4 * steps, second_s,
                second_s * 1e9 / double(objects) / double(4 * steps));
    std::printf("lanes failed                %zu\n", failed);
    return failed == 0 ? 0 : 1;
}
