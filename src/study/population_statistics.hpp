// Reductions of the study's runs: the single technote orbit (lane 0) and the
// spread over the population, each measured against the reference run.
#pragma once

#include <cstddef>
#include <vector>

#include "study/study_run.hpp"

namespace swarmprop::study {

// Mean, standard deviation, median and maximum of a set of values; nan for an empty set.
struct spread {
    double mean, stddev, median, max;
    std::size_t count;
};
spread spread_of(std::vector<double> values);

// Everything one row of the output says about one run (lengths in m).
struct run_summary {
    // Lane 0: time mean and standard deviation of each element; nan if it did not survive.
    std::array<double, element_count> single_mean, single_std;
    double single_sma_drift;   // lane 0's time-mean SMA minus the reference's
    double single_position_error;  // |r - r_ref| after the duration
    std::size_t lanes, lanes_lost;
    // Over the surviving lanes: per-lane time standard deviations, per-lane
    // drifts (time-mean SMA minus the same lane's in the reference run) and
    // final position errors.
    std::array<spread, element_count> std_over_lanes;
    spread sma_drift, abs_sma_drift, position_error;
    // Measured: thread CPU time (and wall time) in propagator::step / (lanes x
    // steps), over the timed steps (every 8th, see run_result).
    double ns_per_object_step, ns_per_object_step_wall;
};

run_summary summarise(const run_result& run, const run_result& reference);

}  // namespace swarmprop::study
