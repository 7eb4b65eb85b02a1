// summary.md: the numbers that answer the claims of SPEC section 7 (the
// technote's Section 6), computed from the runs; docs/technote_study.md
// interprets them. Criteria, all in km of the osculating elements:
//   - "keeps" a threshold: the largest step h of the sweep such that every
//     step <= h meets it (so a lucky value beyond the first failure does not count);
//   - the floor: the reference run's value (RK8 at the reference step);
//   - observed order: least-squares slope of log(median over lanes of |SMA
//     drift|) against log(step) over the steps where that median lies within
//     [1e-6, 1e-1] km (above the reference's own noise, below breakdown).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/population_statistics.hpp"
#include "study/study_run.hpp"

namespace swarmprop::study {

// The runs of one method, by increasing step (pointers into `runs`/`summaries`).
struct method_series {
    method_id method;
    std::vector<const run_result*> runs;
    std::vector<const run_summary*> summaries;
};
method_series series_of(method_id m, const study_runs& runs, const std::vector<run_summary>& summaries);

// The largest step such that `keeps` holds at it and at every smaller step; nullopt if the smallest fails.
std::optional<double> largest_step_keeping(const method_series& s,
                                           const std::function<bool(const run_summary&)>& keeps);

// The observed order (see above); nullopt with fewer than two usable steps.
std::optional<double> observed_drift_order(const method_series& s);

std::string summary_markdown(const study_settings& settings, const study_runs& runs,
                             const std::vector<run_summary>& summaries);

}  // namespace swarmprop::study
