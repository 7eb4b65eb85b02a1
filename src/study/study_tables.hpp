// The study's CSV files: accuracy.csv (the technote orbit, the columns)
// and population.csv (the spread over the population). Lengths in km,
// altitudes above the technote's Earth radius of 6371.01 km.
#pragma once

#include <string>
#include <vector>

#include "study/population_statistics.hpp"
#include "study/study_run.hpp"

namespace swarmprop::study {

// One summary per run of `runs.runs`, in the same order.
std::vector<run_summary> summarise_all(const study_runs& runs);

// Header
// method,step_s,sma_mean_km,sma_std_km,pea_mean_km,pea_std_km,apa_mean_km,apa_std_km,evals_per_step,ns_per_object_step
// then one row per run; "sma" is the semi-major axis minus 6371.01 km (the
// mean altitude), "pea"/"apa" perigee/apogee altitude; nan for an orbit that
// hit the Earth, went non-finite or stopped being an ellipse.
std::string accuracy_csv(const study_runs& runs, const std::vector<run_summary>& summaries);

// One row per run with the population columns (see docs/technote_study.md).
std::string population_csv(const study_runs& runs, const std::vector<run_summary>& summaries);

// Numbers as the CSV files write them: 10 significant digits, "nan" for NaN.
std::string csv_number(double x);

}  // namespace swarmprop::study
