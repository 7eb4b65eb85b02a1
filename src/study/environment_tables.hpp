// The environment study's results as text: the position difference of each
// variant to the full model, per object kind and sample time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "study/environment_study.hpp"

namespace swarmprop::study {

// Over the lanes of one kind that are ok in both runs at that time.
struct difference_row {
    std::string force;  // environment_variant_name of the variant
    std::string kind;
    double t = 0.0;               // s
    std::size_t objects = 0;      // lanes compared
    std::size_t excluded = 0;     // lanes of the kind lost (decayed, impact) in either run
    double median = 0.0, p90 = 0.0, max = 0.0;  // |r_variant - r_full|, m; nan without lanes
};

// The q-quantile (0..1) of values, linear between order statistics
// (Hyndman & Fan 1996, definition 7, as numpy's default); nan for none.
double quantile(std::vector<double> values, double q);

// Every variant but the full model, every kind, every sample time.
std::vector<difference_row> difference_rows(const environment_runs& runs, const environment_population& population);

// The CSV: header force,kind,t_s,objects,excluded,median_m,p90_m,max_m.
std::string difference_csv(const std::vector<difference_row>& rows);

// summary.md: the settings, the population and the rows at the last time.
std::string environment_summary(const environment_settings& settings, const environment_population& population,
                                const environment_runs& runs, const std::vector<difference_row>& rows);

}  // namespace swarmprop::study
