#include "study/study_run.hpp"

#include <tbb/info.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "study/technote_orbit.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/propagator.hpp"

namespace swarmprop::study {

namespace {

using clock_type = std::chrono::steady_clock;
constexpr std::size_t max_lanes = std::size_t(1) << 20;

double thread_cpu_seconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string text(double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
}

void check_step(double step, double duration, const std::string& origin) {
    if (!std::isfinite(step) || !(step > 0.0))
        throw input_error(origin + " " + text(step) + " s: a step must be finite and > 0");
    if (step > duration)
        throw input_error(origin + " " + text(step) + " s is longer than the duration " + text(duration) + " s");
}

// Steps of the grid t_k = k * step; a remainder of more than 1e-9 steps
// adds a shortened last step (as propagator::propagate does).
std::size_t step_count(double duration, double step) {
    std::size_t n = static_cast<std::size_t>(std::floor(duration / step));
    if (std::fma(-double(n), step, duration) > 1e-9 * step) ++n;
    return std::max<std::size_t>(n, 1);
}

}  // namespace

void validate(const study_settings& s) {
    if (!std::isfinite(s.duration) || !(s.duration > 0.0))
        throw input_error("study duration " + text(s.duration) + " s must be finite and > 0");
    if (s.lanes == 0) throw input_error("study population: needs at least one lane");
    // Every lane is sampled at every step of every run: 2^20 lanes already take days.
    if (s.lanes > max_lanes)
        throw input_error("study population " + std::to_string(s.lanes) + ": at most " + std::to_string(max_lanes));
    if (s.methods.empty()) throw input_error("study methods: the list is empty");
    if (s.steps.empty()) throw input_error("study steps: the list is empty");
    std::set<int> methods;
    for (method_id m : s.methods) {
        if (static_cast<int>(m) < 0 || static_cast<int>(m) >= method_count)
            throw input_error("study methods: not a method of the registry");
        if (!methods.insert(static_cast<int>(m)).second)
            throw input_error("study methods: " + std::string(method(m).name) + " is listed twice");
    }
    std::set<double> steps;
    for (double h : s.steps) {
        check_step(h, s.duration, "study step");
        if (!steps.insert(h).second) throw input_error("study steps: " + text(h) + " s is listed twice");
    }
    check_step(s.reference_step, s.duration, "study reference step");
}

run_result run_configuration(const study_settings& settings, const swarm_state& initial, method_id m,
                             double step) {
    const auto start = clock_type::now();
    propagator_options options;
    options.method = m;
    options.forces = settings.forces;
    // One thread per configuration: a call with more threads pays for waking
    // TBB's workers, ~1e3 times a one-step call over 1,024 lanes.
    options.threads = 1;
    options.tile_lanes = initial.padded_size();
    // The technote's study compares the integrators themselves: Cowell. (At
    // the default threshold its 217 km orbit would be stabilised from 5.3 s.)
    options.stabilise = stabilise_mode::off;
    const propagator engine(options);

    swarm_state state = initial;
    osculating_statistics stats(state.size());
    stats.add(state);
    const std::size_t n = step_count(settings.duration, step);
    // The cost of the steps is timed on every 8th step only (wall and thread
    // CPU time): reading the thread CPU clock is a system call, which on every
    // step added ~10 % to the run.
    constexpr std::size_t timing_stride = 8;
    clock_type::duration in_step{};
    double cpu_in_step = 0.0;
    std::size_t timed_steps = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = double(k) * step;
        const double h = k + 1 == n ? settings.duration - t : step;
        if (k % timing_stride == 0) {
            const auto before = clock_type::now();
            const double cpu_before = thread_cpu_seconds();
            engine.step(state, t, h);
            cpu_in_step += thread_cpu_seconds() - cpu_before;
            in_step += clock_type::now() - before;
            ++timed_steps;
        } else {
            engine.step(state, t, h);
        }
        stats.add(state);
    }

    run_result r;
    r.method = m;
    r.step = step;
    r.steps_taken = n;
    const std::size_t lanes = state.size();
    for (int q = 0; q < element_count; ++q) {
        r.mean[q].resize(lanes);
        r.stddev[q].resize(lanes);
        for (std::size_t i = 0; i < lanes; ++i) {
            r.mean[q][i] = stats.mean(static_cast<element>(q), i);
            r.stddev[q][i] = stats.stddev(static_cast<element>(q), i);
        }
    }
    r.survived.resize(lanes);
    for (std::size_t i = 0; i < lanes; ++i)
        r.survived[i] = state.status(i) == lane_status::ok && stats.always_elliptic(i);
    const auto x = state.values(component::x), y = state.values(component::y), z = state.values(component::z);
    r.final_x.assign(x.begin(), x.end());
    r.final_y.assign(y.begin(), y.end());
    r.final_z.assign(z.begin(), z.end());
    r.timed_steps = timed_steps;
    r.propagate_seconds = std::chrono::duration<double>(in_step).count();
    r.propagate_cpu_seconds = cpu_in_step;
    r.total_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
    return r;
}

const run_result& study_runs::at(method_id m, double step) const {
    for (const run_result& r : runs)
        if (r.method == m && r.step == step) return r;
    throw std::out_of_range("study_runs::at: no run of " + std::string(method(m).name) + " at " + text(step) +
                            " s");
}

study_runs run_study(const study_settings& settings, const progress_callback& progress) {
    validate(settings);
    const auto start = clock_type::now();
    const swarm_state initial = technote_population(settings.lanes);

    struct job {
        method_id method;
        double step;
        double cost;  // force evaluations x steps: longest first balances the workers
    };
    std::vector<job> jobs;
    for (method_id m : settings.methods)
        for (double h : settings.steps)
            jobs.push_back({m, h, double(method(m).evaluations_per_step) * double(step_count(settings.duration, h))});
    const bool reference_in_sweep =
        std::find(settings.methods.begin(), settings.methods.end(), settings.reference_method) !=
            settings.methods.end() &&
        std::find(settings.steps.begin(), settings.steps.end(), settings.reference_step) != settings.steps.end();
    const std::size_t sweep_size = jobs.size();
    if (!reference_in_sweep) {
        const method_id m = settings.reference_method;
        jobs.push_back({m, settings.reference_step,
                        double(method(m).evaluations_per_step) *
                            double(step_count(settings.duration, settings.reference_step))});
    }
    std::vector<std::size_t> order(jobs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });

    std::vector<run_result> results(jobs.size());
    const unsigned threads = std::min<unsigned>(
        settings.threads ? settings.threads : unsigned(tbb::info::default_concurrency()), unsigned(jobs.size()));
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < order.size();) {
            const job& j = jobs[order[i]];
            try {
                results[order[i]] = run_configuration(settings, initial, j.method, j.step);
                const std::lock_guard lock(mutex);
                ++done;
                if (progress) progress(results[order[i]], done, jobs.size());
            } catch (...) {
                const std::lock_guard lock(mutex);
                if (!failure) failure = std::current_exception();
                next = order.size();  // the others stop after their current run
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);

    study_runs out;
    out.threads = threads;
    if (!reference_in_sweep) {
        out.reference = std::move(results.back());
        results.pop_back();
    }
    results.resize(sweep_size);
    out.runs = std::move(results);
    if (reference_in_sweep) out.reference = out.at(settings.reference_method, settings.reference_step);
    out.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
    return out;
}

}  // namespace swarmprop::study
