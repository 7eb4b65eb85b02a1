#include "study/study_tables.hpp"

#include <cmath>
#include <cstdio>

#include "study/technote_orbit.hpp"

namespace swarmprop::study {

namespace {

double km(double metres) { return metres / 1000.0; }
double altitude_km(double metres) { return (metres - technote_earth_radius) / 1000.0; }

std::string row(std::initializer_list<std::string> fields) {
    std::string line;
    for (const std::string& f : fields) line += (line.empty() ? "" : ",") + f;
    return line + "\n";
}

}  // namespace

std::string csv_number(double x) {
    if (std::isnan(x)) return "nan";
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", x);
    return text;
}

std::vector<run_summary> summarise_all(const study_runs& runs) {
    std::vector<run_summary> out;
    out.reserve(runs.runs.size());
    for (const run_result& r : runs.runs) out.push_back(summarise(r, runs.reference));
    return out;
}

std::string accuracy_csv(const study_runs& runs, const std::vector<run_summary>& summaries) {
    std::string csv =
        "method,step_s,sma_mean_km,sma_std_km,pea_mean_km,pea_std_km,apa_mean_km,apa_std_km,evals_per_step,"
        "ns_per_object_step\n";
    for (std::size_t k = 0; k < runs.runs.size(); ++k) {
        const run_result& r = runs.runs[k];
        const run_summary& s = summaries[k];
        csv += row({std::string(method(r.method).name), csv_number(r.step),
                    csv_number(altitude_km(s.single_mean[0])), csv_number(km(s.single_std[0])),
                    csv_number(altitude_km(s.single_mean[1])), csv_number(km(s.single_std[1])),
                    csv_number(altitude_km(s.single_mean[2])), csv_number(km(s.single_std[2])),
                    std::to_string(method(r.method).evaluations_per_step), csv_number(s.ns_per_object_step)});
    }
    return csv;
}

std::string population_csv(const study_runs& runs, const std::vector<run_summary>& summaries) {
    std::string csv =
        "method,step_s,evals_per_step,technote_evals_per_step,lanes,lanes_lost,"
        "sma_std_mean_km,sma_std_median_km,sma_std_max_km,pea_std_mean_km,pea_std_max_km,"
        "apa_std_mean_km,apa_std_max_km,sma_drift_mean_km,sma_drift_std_km,sma_abs_drift_median_km,"
        "sma_abs_drift_max_km,single_sma_drift_km,pos_err_median_km,pos_err_max_km,single_pos_err_km,"
        "ns_per_object_step,ns_per_object_step_wall,run_s\n";
    for (std::size_t k = 0; k < runs.runs.size(); ++k) {
        const run_result& r = runs.runs[k];
        const run_summary& s = summaries[k];
        const method_info& m = method(r.method);
        const auto& sd = s.std_over_lanes;
        csv += row({std::string(m.name), csv_number(r.step), std::to_string(m.evaluations_per_step),
                    std::to_string(m.technote_evaluations), std::to_string(s.lanes),
                    std::to_string(s.lanes_lost), csv_number(km(sd[0].mean)), csv_number(km(sd[0].median)),
                    csv_number(km(sd[0].max)), csv_number(km(sd[1].mean)), csv_number(km(sd[1].max)),
                    csv_number(km(sd[2].mean)), csv_number(km(sd[2].max)), csv_number(km(s.sma_drift.mean)),
                    csv_number(km(s.sma_drift.stddev)), csv_number(km(s.abs_sma_drift.median)),
                    csv_number(km(s.abs_sma_drift.max)), csv_number(km(s.single_sma_drift)),
                    csv_number(km(s.position_error.median)), csv_number(km(s.position_error.max)),
                    csv_number(km(s.single_position_error)), csv_number(s.ns_per_object_step),
                    csv_number(s.ns_per_object_step_wall), csv_number(r.total_seconds)});
    }
    return csv;
}

}  // namespace swarmprop::study
