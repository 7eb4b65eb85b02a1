// Runs the technote study's configurations: every (method, step) propagates the
// whole population for the study's duration with the batch propagator (one
// thread each), sampling osculating elements after every step; the
// configurations run in parallel, one per core.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "study/osculating_statistics.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::study {

struct study_settings {
    std::vector<method_id> methods;  // in output order
    std::vector<double> steps;       // s, in output order
    std::size_t lanes = 1024;        // population size; lane 0 is the technote orbit
    double duration = 10.0 * 86400.0;
    force_model forces{};            // Earth, Moon, Sun; epoch J2000.0 unless set
    unsigned threads = 0;            // configurations run at once; 0 = all cores
    // The run that the others' drift and final position error are measured against.
    method_id reference_method = method_id::rk8;
    double reference_step = 10.0;
};

// Throws input_error naming the setting for an empty method or step list, a
// step that is not finite and > 0 or is longer than the duration, a duplicate
// step or method, lanes == 0 or > 2^20, or a duration that is not finite and > 0.
void validate(const study_settings& settings);

// The result of one (method, step) over the population.
struct run_result {
    method_id method = method_id::rk4;
    double step = 0.0;           // s
    std::size_t steps_taken = 0;  // the last step is shortened if step does not divide the duration
    // Per lane: time mean and standard deviation (m) of each element, over the
    // initial state and the state after every step.
    std::array<std::vector<double>, element_count> mean, stddev;
    // Per lane: status ok at the end and elliptic at every sample ("survived").
    std::vector<unsigned char> survived;
    std::vector<double> final_x, final_y, final_z;  // m
    // Timing of the steps k = 0, 8, 16, ... (timed_steps of them): wall time
    // and CPU time of the running thread inside propagator::step. The CPU time
    // is the cost of the steps even when the machine is shared (wall time then
    // includes the time the thread waited for a core).
    std::size_t timed_steps = 0;
    double propagate_seconds = 0.0;
    double propagate_cpu_seconds = 0.0;
    double total_seconds = 0.0;  // including the sampling
    unsigned char ok(std::size_t lane) const noexcept { return survived[lane]; }
};

// One configuration on a copy of `initial`; runs on the calling thread.
run_result run_configuration(const study_settings& settings, const swarm_state& initial, method_id method,
                             double step);

struct study_runs {
    std::vector<run_result> runs;  // methods x steps, method-major, in settings order
    run_result reference;
    double wall_seconds;           // the whole sweep
    unsigned threads;              // configurations that ran at once
    const run_result& at(method_id m, double step) const;  // throws std::out_of_range if absent
};

// Called after each configuration finishes (from the worker that ran it,
// serialised by a mutex): the result, and how many are done of how many.
using progress_callback = std::function<void(const run_result&, std::size_t done, std::size_t total)>;

// Validates, then runs everything; the reference run is reused from the sweep
// when the sweep contains it. Results do not depend on the thread count.
study_runs run_study(const study_settings& settings, const progress_callback& progress = {});

}  // namespace swarmprop::study
