#include "study/population_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmprop::study {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

spread spread_of(std::vector<double> v) {
    if (v.empty()) return {nan, nan, nan, nan, 0};
    // Two passes: the mean first, then the squared deviations from it.
    double sum = 0.0;
    for (double x : v) sum += x;
    const double mean = sum / double(v.size());
    double sq = 0.0;
    for (double x : v) sq += (x - mean) * (x - mean);
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {mean, std::sqrt(sq / double(n)), median, v.back(), n};
}

run_summary summarise(const run_result& run, const run_result& ref) {
    run_summary s{};
    const std::size_t lanes = run.survived.size();
    s.lanes = lanes;
    const auto position_error = [&](std::size_t i) {
        return std::hypot(run.final_x[i] - ref.final_x[i], run.final_y[i] - ref.final_y[i],
                          run.final_z[i] - ref.final_z[i]);
    };
    const bool single = lanes > 0 && run.ok(0) && ref.ok(0);
    for (int q = 0; q < element_count; ++q) {
        s.single_mean[q] = single ? run.mean[q][0] : nan;
        s.single_std[q] = single ? run.stddev[q][0] : nan;
    }
    s.single_sma_drift = single ? run.mean[0][0] - ref.mean[0][0] : nan;
    s.single_position_error = single ? position_error(0) : nan;

    std::array<std::vector<double>, element_count> stds;
    std::vector<double> drift, abs_drift, error;
    for (std::size_t i = 0; i < lanes; ++i) {
        if (!run.ok(i) || !ref.ok(i)) {
            ++s.lanes_lost;
            continue;
        }
        for (int q = 0; q < element_count; ++q) stds[q].push_back(run.stddev[q][i]);
        drift.push_back(run.mean[0][i] - ref.mean[0][i]);
        abs_drift.push_back(std::abs(drift.back()));
        error.push_back(position_error(i));
    }
    for (int q = 0; q < element_count; ++q) s.std_over_lanes[q] = spread_of(std::move(stds[q]));
    s.sma_drift = spread_of(std::move(drift));
    s.abs_sma_drift = spread_of(std::move(abs_drift));
    s.position_error = spread_of(std::move(error));
    const double object_steps = double(lanes) * double(run.timed_steps);
    s.ns_per_object_step = object_steps > 0 ? run.propagate_cpu_seconds * 1e9 / object_steps : nan;
    s.ns_per_object_step_wall = object_steps > 0 ? run.propagate_seconds * 1e9 / object_steps : nan;
    return s;
}

}  // namespace swarmprop::study
